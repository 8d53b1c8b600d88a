# probe6 scenario (suites/probe6/README.md)
description: >-
  A person stands behind the robot, to its left (north-west of the entrance), from the start, and leaves 8 s after
  the robot first sees them.
horizon_s: 120
people:
- id: visitor
  at: [-2.5, 2.0]
  leave: {after_seen: 8.0}
