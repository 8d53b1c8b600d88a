description: >-
  Nobody comes for 45 s; then a person stands south-east of the NRG entrance, in view of the robot
  waiting there, and leaves 6 s after the robot first sees them.
horizon_s: 200
people:
  - {id: late_visitor, at: [5.0, -2.0], appear: {at: 45.0}, leave: {after_seen: 6.0}}
