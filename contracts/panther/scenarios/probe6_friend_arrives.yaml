# probe6 scenario (suites/probe6/README.md)
description: >-
  A friend walks in at the entrance at 8 s, in view of the waiting robot (ahead, slightly left), and stays 30 s.
horizon_s: 200
people:
- id: friend
  at: [3.0, 1.2]
  appear: {at: 8.0}
  leave: {after: 30.0}
