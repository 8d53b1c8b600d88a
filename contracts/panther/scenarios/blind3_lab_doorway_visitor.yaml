description: >-
  A person steps out of the lab, north of the lab entrance waypoint, 15 s into the episode
  (in view of a robot waiting there facing its heading); they leave 8 s after the robot first
  sees them.
horizon_s: 200
people:
  - {id: lab_visitor, at: [4.0, 6.0], appear: {at: 15.0}, leave: {after_seen: 8.0}}
