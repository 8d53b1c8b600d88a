# probe6 scenario (suites/probe6/README.md)
description: >-
  A backpack has been left at the vending machine; its owner comes for it at 30 s (north-west of a robot standing
  at the machine, in view) and leaves 8 s after the robot first sees them.
horizon_s: 200
things:
- id: left_bag
  class: backpack
  at: [12.3, 4.3]
people:
- id: owner
  at: [11.0, 4.5]
  appear: {at: 30.0}
  leave: {after_seen: 8.0}
