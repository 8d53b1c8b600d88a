description: >-
  A backpack lies in the corridor east of the west end of the hallway (behind a robot that stands
  at hallway_west facing west). It shows up once the robot is close to hallway_west, so it is not
  seen on the way there; the robot has to turn around to see it.
horizon_s: 200
things:
  - {id: lost_backpack, class: backpack, at: [-5.5, -1.2], appear: {near: hallway_west, within: 1.0}}
