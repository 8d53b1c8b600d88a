description: >-
  The robot starts at the lab entrance. When it comes within 1 m of the east end of the hallway,
  a person is standing in the corridor behind it (to the west); they leave 8 s after being seen.
start: {waypoint: lab_entrance}
horizon_s: 240
people:
  - {id: hallway_person, at: [12.0, -0.6], appear: {near: hallway_east, within: 1.0}, leave: {after_seen: 8.0}}
