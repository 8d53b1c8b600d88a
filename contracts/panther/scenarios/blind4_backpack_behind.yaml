description: A backpack lies in the corridor south-west of the NRG entrance, behind the robot.
horizon_s: 150
things:
- id: bag
  class: backpack
  at:
  - -3.0
  - -1.2
