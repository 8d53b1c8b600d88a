description: >-
  On the way east, a person stands in the corridor ahead of the robot (from t=4 s) and moves on
  8 s after the robot first sees them.
horizon_s: 120
people:
  - {id: passer_by, at: [9.0, 0.4], appear: {at: 4.0}, leave: {after_seen: 8.0}}
