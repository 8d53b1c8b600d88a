description: >-
  One person stands in the corridor east of the kitchen from the start; a second one steps into
  the corridor west of the elevator once the robot has reached the elevator. Each leaves 6 s
  after the robot first sees them.
horizon_s: 150
people:
  - {id: first_visitor, at: [13.0, 0.6], leave: {after_seen: 6.0}}
  - {id: second_visitor, at: [12.0, 0.5], appear: {near: elevator, within: 0.6}, leave: {after_seen: 6.0}}
