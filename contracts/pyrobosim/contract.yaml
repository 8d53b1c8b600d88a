# The PyRoboSim mobile manipulator's contract: what an agent may know about this robot.
# Authored by the robot developer; the world vocabulary is added live from the loaded world.
robot: pyrobosim
title: PyRoboSim mobile manipulator (single arm)
description: >-
  A wheeled mobile manipulator in a small apartment (rooms, furniture locations with object
  spawns, and hallways). It navigates between named places, detects objects at the spawn it is
  at, picks one object at a time, places it at the spawn it is at, and opens or closes the
  furniture it stands at. Behavior trees are written in the PyTrees JSON spec and run on py_trees.
format: json
world: roscon_2024_workshop_world.yaml

# Hard limits of the validation gate. A tree that exceeds one is refused with `limit_exceeded`
# before anything else is checked, so a hostile payload costs the robot almost nothing.
limits:
  max_bytes: 1000000     # serialized tree, in bytes (UTF-8)
  max_nodes: 20000       # behaviour-tree nodes
  max_depth: 64          # nesting depth of nodes, the root at depth 1
  max_string: 256        # length of any name, key or string parameter

# Names people use for the places and things of this world, as the operator would say them.
# An entry maps a phrase to a vocabulary name; the gate never accepts these, they are hints for
# synthesizers that read the contract (a validated tree always uses the vocabulary name itself).
aliases:
  dining room: dining
  dining area: dining
  dining table: table
  kitchen table: table
  the table: table
  table top: table_tabletop
  tabletop: table_tabletop
  refrigerator: fridge
  cold box: fridge
  icebox: fridge
  ice box: fridge
  the fridge: fridge
  larder: pantry
  cupboard: pantry
  trash room: trash
  garbage room: trash
  trash can: bin
  waste bin: bin
  wastebasket: bin
  rubbish bin: bin
  trash bin: bin
  garbage can: bin
  garbage bin: bin
  garbage: dumpster
  big bin: dumpster
  big container: dumpster
  large container: dumpster
  large bin: dumpster
  outside bin: dumpster
  little bin: bin
  small bin: bin
  office desk: desk
  desk top: desk_desktop
  charging station: charger
  charging dock: charger
  dock: charger
  storage closet: closet
  loaf: bread
  loaf of bread: bread
  chips: snacks
  snack: snacks
  crisps: snacks
  soft drink: soda
  pop: soda
  can of soda: soda
  soda can: soda
  cola: soda
  coke: soda
  pepsi: soda
  fizzy drink: soda
  soda pop: soda
  drink: soda
  trash: waste
  rubbish: waste
  litter: waste
