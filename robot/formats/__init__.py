"""Tree formats: each module parses text into the IR (``parse``) and serializes it (``to_dict``/``dumps``)."""

from robot.formats import json_spec

#: Format name -> module. The gate picks the parser by the submission's format.
FORMATS = {"json": json_spec}

#: File extension -> format name, for the CLI.
EXTENSIONS = {".json": "json"}
