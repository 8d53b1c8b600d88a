# probe6 scenario (suites/probe6/README.md)
description: >-
  Two people walk in at the entrance within the first minute, both in the camera's view of the robot waiting there:
  at 5 s (ahead, to the left) and at 25 s (ahead, slightly right); each leaves 6 s after the robot first sees them.
horizon_s: 90
people:
- id: first_guest
  at: [4.0, 1.5]
  appear: {at: 5.0}
  leave: {after_seen: 6.0}
- id: second_guest
  at: [6.0, -0.8]
  appear: {at: 25.0}
  leave: {after_seen: 6.0}
