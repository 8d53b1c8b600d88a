"""The console's screens: main (and its replay twin), the confirm modal, the editor, the contract."""
