description: Nobody until 15 s; then a person walks up ahead of the robot at the NRG entrance and leaves 5 s after being seen.
horizon_s: 120
people:
- id: visitor
  at:
  - 5.0
  - 0.8
  appear:
    at: 15.0
  leave:
    after_seen: 5.0
