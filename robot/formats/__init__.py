"""Tree formats: each module parses text into the IR (``parse``) and serializes it (``to_dict``/``dumps``).

A format knows no contract. What a format needs of the contract before the gate's checks (BT.CPP
XML converts port strings by their declared types) is the robot's: robot/btcpp_contract.py.
"""

from robot.formats import btcpp_xml, json_spec

#: Format name -> module. The gate picks the parser by the submission's format.
FORMATS = {"json": json_spec, "xml": btcpp_xml}

#: File extension -> format name, for the CLI.
EXTENSIONS = {".json": "json", ".xml": "xml"}
