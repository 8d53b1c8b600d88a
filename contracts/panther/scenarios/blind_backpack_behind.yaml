description: >-
  A backpack lies on the floor behind the robot's start, to the south-west of the NRG entrance
  (out of the camera's view until the robot turns); nobody around.
horizon_s: 120
things:
  - {id: lost_backpack, class: backpack, at: [-2.0, -1.5]}
