# probe6 scenario (suites/probe6/README.md)
description: >-
  Just after the robot sets off east, a person steps into the corridor right in front of it (short of the lab) and
  leaves 6 s after the robot first sees them.
horizon_s: 120
people:
- id: student
  at: [3.6, 0.3]
  appear: {at: 1.5}
  leave: {after_seen: 6.0}
