# probe6 scenario (suites/probe6/README.md)
description: >-
  A person stands in the corridor ahead of the robot (east of the lab) from 6 s and moves on 8 s after the robot
  first sees them.
horizon_s: 150
people:
- id: colleague
  at: [9.0, 0.5]
  appear: {at: 6.0}
  leave: {after_seen: 8.0}
