description: >-
  A person stands in the corridor east of the lab from the start, in the robot's way to the
  east end; they walk off 10 s after the robot first sees them.
horizon_s: 120
people:
  - {id: blocker, at: [10.0, 0.3], leave: {after_seen: 10.0}}
