description: >-
  The robot waits at the NRG entrance facing east; after 8 s a person steps up behind it (to the
  west, out of the camera's view) and leaves 8 s after the robot first sees them.
horizon_s: 120
people:
  - {id: visitor, at: [-3.0, 1.5], appear: {at: 8.0}, leave: {after_seen: 8.0}}
