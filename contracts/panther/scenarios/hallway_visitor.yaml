description: >-
  When the robot first reaches the west end of the hallway, a person steps into the corridor
  towards the east; they leave 6 s after the robot first sees them.
horizon_s: 240
people:
  - {id: visitor, at: [6.0, 0.8], appear: {near: hallway_west, within: 1.0}, leave: {after_seen: 6.0}}
