description: >-
  At 20 s a person appears in the corridor ahead of the robot, near the kitchen entrance, and
  stays a minute.
horizon_s: 120
people:
  - {id: visitor, at: [7.0, -1.0], appear: {at: 20.0}, leave: {after: 60.0}}
