description: >-
  Two people show up during a kitchen-elevator patrol: one east of the kitchen entrance once the
  robot has reached it, one west of the elevator once the robot has reached that; each leaves
  6 s after the robot first sees them.
horizon_s: 300
people:
  - {id: first_guest, at: [10.0, -1.2], appear: {near: kitchen_entrance, within: 1.0}, leave: {after_seen: 6.0}}
  - {id: second_guest, at: [15.0, 1.0], appear: {near: elevator, within: 0.6}, leave: {after_seen: 6.0}}
