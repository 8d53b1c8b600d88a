# probe6 scenario (suites/probe6/README.md)
description: >-
  Nobody comes to the elevator. A cleaner's backpack is set down near the west end of the hallway at 75 s, where
  a robot driving west along the corridor then sees it.
horizon_s: 250
things:
- id: cleaners_bag
  class: backpack
  at: [-9.0, -1.0]
  appear: {at: 75.0}
