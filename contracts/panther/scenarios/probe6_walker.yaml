# probe6 scenario (suites/probe6/README.md)
description: >-
  At 5 s a person crosses the corridor ahead of a robot driving east (from the kitchen side to the lab side, 0.3
  m/s), stays there, and leaves at 20 s.
horizon_s: 120
people:
- id: walker
  at: [7.0, -1.3]
  appear: {at: 5.0}
  leave: {after: 15.0}
  walk:
    to: [7.0, 1.3]
    speed: 0.3
