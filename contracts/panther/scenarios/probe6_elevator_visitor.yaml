# probe6 scenario (suites/probe6/README.md)
description: >-
  A visitor steps out next to the elevator at 35 s (north-east of a robot waiting there, in view but off to its
  right) and leaves 8 s after the robot first sees them.
horizon_s: 200
people:
- id: visitor
  at: [19.0, 5.5]
  appear: {at: 35.0}
  leave: {after_seen: 8.0}
