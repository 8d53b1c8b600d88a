description: >-
  Nobody around for the first minute; at 60 s a person steps into the corridor just north of the
  kitchen entrance and leaves 6 s after the robot first sees them. Horizon 200 s.
horizon_s: 200
people:
  - {id: late_visitor, at: [8.0, -1.0], appear: {at: 60.0}, leave: {after_seen: 6.0}}
