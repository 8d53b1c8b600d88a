# The Husarion Panther's contract: what an agent may know about this robot.
# Authored by the robot developer; the world vocabulary (waypoints, detection classes) is added
# live from the robot's map and detector.
robot: panther
title: Husarion Panther mobile base (Nav2, person detector)
description: >-
  A four-wheeled skid-steer outdoor/indoor base on one floor of the NRG building. It drives to
  named Nav2 waypoints, spins in place, drives forward, backs up and waits (pre-behaviorized Nav2
  actions), and it sees people, chairs and backpacks through a camera detector with a limited
  field of view (about 70 degrees, 8 m): it must turn to see what is beside or behind it. A
  heading controller keeps it facing a detected target. It has no arm, no speaker, no screen and
  cannot open doors or call elevators. Behavior trees are BehaviorTree.CPP v4 XML and run with
  BT.CPP semantics.
format: xml
world: world.yaml

# Hard limits of the validation gate; anything larger is refused with `limit_exceeded` first.
limits:
  max_bytes: 1000000
  max_nodes: 20000
  max_depth: 64
  max_string: 256

# Names operators use -> the vocabulary name to write (hints for synthesizers; the gate accepts
# only the vocabulary names themselves).
aliases:
  home: nrg_entrance
  base: nrg_entrance
  home base: nrg_entrance
  the entrance: nrg_entrance
  nrg entrance: nrg_entrance
  NRG entrance: nrg_entrance
  main entrance: nrg_entrance
  front door: nrg_entrance
  front entrance: nrg_entrance
  main door: nrg_entrance
  start: nrg_entrance
  lab: lab_entrance
  the lab: lab_entrance
  lab entrance: lab_entrance
  kitchen: kitchen_entrance
  the kitchen: kitchen_entrance
  kitchen entrance: kitchen_entrance
  vending machine: vending_machine
  vending machines: vending_machine
  vending: vending_machine
  snack machine: vending_machine
  the elevator: elevator
  lift: elevator
  elevators: elevator
  stairs: staircase
  stairwell: staircase
  the stairs: staircase
  east hallway: hallway_east
  east hall: hallway_east
  east end of the hallway: hallway_east
  west hallway: hallway_west
  west hall: hallway_west
  west end of the hallway: hallway_west
  people: person
  someone: person
  somebody: person
  anyone: person
  anybody: person
  a person: person
  human: person
  visitor: person
  guest: person
  seat: chair
  bag: backpack
  rucksack: backpack
