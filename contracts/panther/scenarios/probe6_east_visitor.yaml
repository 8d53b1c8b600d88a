# probe6 scenario (suites/probe6/README.md)
description: >-
  Nobody around until the robot first reaches the east end of the hallway; then a person stands in the corridor
  behind it, towards the vending machine, and leaves 10 s after being seen.
horizon_s: 250
people:
- id: visitor
  at: [12.5, -1.2]
  appear: {near: hallway_east, within: 1.0}
  leave: {after_seen: 10.0}
