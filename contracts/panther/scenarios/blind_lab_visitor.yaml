description: >-
  15 s in, a person steps up just north of the lab entrance (in view of a robot standing there);
  they leave 8 s after the robot first sees them.
horizon_s: 120
people:
  - {id: lab_visitor, at: {waypoint: lab_entrance, offset: [0.3, 2.5]}, appear: {at: 15.0}, leave: {after_seen: 8.0}}
