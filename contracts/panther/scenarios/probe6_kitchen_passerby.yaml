# probe6 scenario (suites/probe6/README.md)
description: >-
  Someone walks past the kitchen entrance, in view of a robot standing there facing the kitchen, from 29 s to 31
  s only (a robot that arrives at about 11 s sees them only if it is still waiting there 18 s later).
horizon_s: 200
people:
- id: passer_by
  at: [8.0, -4.5]
  appear: {at: 29.0}
  leave: {after: 2.0}
