# probe6 scenario (suites/probe6/README.md)
description: Someone walks up in front of the robot at the entrance at 12 s and stays 20 s.
horizon_s: 120
people:
- id: colleague
  at: [3.5, -1.0]
  appear: {at: 12.0}
  leave: {after: 20.0}
