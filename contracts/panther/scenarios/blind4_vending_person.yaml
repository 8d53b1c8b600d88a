description: When the robot reaches the vending machine, a person is standing in front of it; they leave 8 s after being seen.
horizon_s: 150
people:
- id: buyer
  at:
  - 12.0
  - 4.2
  appear:
    near: vending_machine
    within: 1.0
  leave:
    after_seen: 8.0
