# probe6 scenario (suites/probe6/README.md)
description: A backpack lies on the floor behind the robot (west of the entrance); nobody around.
horizon_s: 120
things:
- id: forgotten_bag
  class: backpack
  at: [-3.0, 0.8]
