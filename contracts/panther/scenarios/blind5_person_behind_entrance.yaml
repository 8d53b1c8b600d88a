description: >-
  The robot stands at the NRG entrance facing east; at 15 s a person steps up behind it (west)
  and leaves 10 s after the robot first sees them.
horizon_s: 90
people:
  - {id: visitor, at: [-3.0, 1.0], appear: {at: 15.0}, leave: {after_seen: 10.0}}
