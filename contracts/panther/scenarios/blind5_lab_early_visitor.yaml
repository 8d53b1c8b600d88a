description: >-
  As soon as the robot reaches the lab entrance, a visitor stands a few metres north of it,
  slightly to the left of straight ahead; they leave 8 s after the robot first sees them.
horizon_s: 120
people:
  - {id: visitor, at: [4.6, 6.0], appear: {near: lab_entrance, within: 1.0}, leave: {after_seen: 8.0}}
