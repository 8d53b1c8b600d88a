description: >-
  A person walks up in front of the robot's start (in view of the NRG entrance) only at 30 s and
  stays 20 s; before that nobody is around.
horizon_s: 120
people:
  - {id: late_visitor, at: [5.0, 0.8], appear: {at: 30.0}, leave: {after: 20.0}}
