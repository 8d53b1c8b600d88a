description: >-
  Nobody is around until the robot first gets close to the east end of the hallway; then a person
  is standing in the corridor behind it, towards the lab, and leaves 10 s after being seen.
horizon_s: 200
people:
  - {id: visitor, at: [12.0, -0.6], appear: {near: hallway_east, within: 1.0}, leave: {after_seen: 10.0}}
