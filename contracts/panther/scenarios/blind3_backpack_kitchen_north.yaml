description: >-
  A backpack lies north of the kitchen entrance, across the corridor: out of the camera's view on
  the way there and at the waypoint's heading (south); the robot has to turn around to see it.
horizon_s: 200
things:
  - {id: lost_backpack, class: backpack, at: [8.8, 4.8]}
