description: >-
  Nobody around for the first minute; at 60 s a person stands in the corridor between the lab
  and the vending machine, and leaves 10 s after the robot first sees them.
horizon_s: 300
people:
  - {id: late_visitor, at: [10.0, 0.8], appear: {at: 60.0}, leave: {after_seen: 10.0}}
