description: >-
  At 5 s a person steps into the corridor ahead of the robot, to the left of its way east; they
  leave 8 s after the robot first sees them.
horizon_s: 120
people:
  - {id: passer_by, at: [9.0, 1.4], appear: {at: 5.0}, leave: {after_seen: 8.0}}
