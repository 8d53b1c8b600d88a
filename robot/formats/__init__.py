"""Tree formats: each module parses text into the IR (``parse``) and serializes it (``to_dict``/``dumps``).

A format may also define ``bind(tree, contract)``: normalization that needs the contract (BT.CPP
XML converts port strings by their declared types); the gate calls it between parse and check.
"""

from robot.formats import btcpp_xml, json_spec

#: Format name -> module. The gate picks the parser by the submission's format.
FORMATS = {"json": json_spec, "xml": btcpp_xml}

#: File extension -> format name, for the CLI.
EXTENSIONS = {".json": "json", ".xml": "xml"}
