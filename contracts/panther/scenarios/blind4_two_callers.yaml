description: Two people come up to the NRG entrance one after the other, ahead of the robot but off its heading; each leaves
  6 s after the robot first sees them.
horizon_s: 60
people:
- id: first_caller
  at:
  - 4.0
  - 2.0
  appear:
    at: 5.0
  leave:
    after_seen: 6.0
- id: second_caller
  at:
  - 6.0
  - 0.5
  appear:
    at: 25.0
  leave:
    after_seen: 6.0
