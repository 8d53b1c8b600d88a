description: >-
  Two people come by the NRG entrance one after the other, both within the camera's view of the
  waiting robot; each leaves 6 s after the robot first sees them.
horizon_s: 60
people:
  - {id: first_visitor, at: [4.0, 1.8], appear: {at: 5.0}, leave: {after_seen: 6.0}}
  - {id: second_visitor, at: [6.0, 2.0], appear: {at: 25.0}, leave: {after_seen: 6.0}}
