description: >-
  A guest walks up south-east of the NRG entrance 6 s into the episode, in view of the robot
  waiting there but off its heading; they stay 40 s.
horizon_s: 200
people:
  - {id: guest, at: [4.0, -2.0], appear: {at: 6.0}, leave: {after: 40.0}}
