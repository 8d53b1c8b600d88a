# probe6 scenario (suites/probe6/README.md)
description: >-
  One person stands in the corridor between the lab and the kitchen from the start; a second steps into the corridor
  by the kitchen once the robot has reached the vending machine. Each leaves 6 s after the robot first sees them.
horizon_s: 250
people:
- id: first_person
  at: [6.5, 0.8]
  leave: {after_seen: 6.0}
- id: second_person
  at: [9.0, -0.9]
  appear: {near: vending_machine, within: 0.5}
  leave: {after_seen: 6.0}
