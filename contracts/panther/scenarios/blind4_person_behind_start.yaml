description: Someone stands in the corridor west of the NRG entrance from the start, behind the robot (out of view); they
  leave 10 s after the robot first sees them.
horizon_s: 120
people:
- id: visitor
  at:
  - -4.0
  - 0.5
  leave:
    after_seen: 10.0
