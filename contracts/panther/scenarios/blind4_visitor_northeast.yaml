description: A visitor walks up north-east of the NRG entrance after 10 s, in the camera's view of a robot facing east but
  off its heading, and leaves 6 s after the robot first sees them.
horizon_s: 120
people:
- id: visitor
  at:
  - 5.0
  - 2.0
  appear:
    at: 10.0
  leave:
    after_seen: 6.0
