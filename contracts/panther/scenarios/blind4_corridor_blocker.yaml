description: From 3 s on a person stands in the corridor east of the lab, in the way of a robot driving east; they move on
  8 s after the robot first sees them.
horizon_s: 150
people:
- id: passer_by
  at:
  - 9.0
  - 0.3
  appear:
    at: 3.0
  leave:
    after_seen: 8.0
