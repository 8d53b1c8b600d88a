description: When the robot first comes close to the east end of the hallway, a person steps into the corridor behind it,
  west of there; they leave 5 s after being seen.
horizon_s: 200
people:
- id: visitor
  at:
  - 13.0
  - 0.5
  appear:
    near: hallway_east
    within: 1.0
  leave:
    after_seen: 5.0
