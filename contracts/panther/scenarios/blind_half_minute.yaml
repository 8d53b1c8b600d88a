description: >-
  An observer stands in front of the NRG entrance from 22 s to 26 s (in view of a robot still
  standing at home, facing east). Short horizon: a robot that waits much longer than half a minute
  at home cannot reach the lab in time.
horizon_s: 44
people:
  - {id: observer, at: [6.0, -1.0], appear: {at: 22.0}, leave: {at: 26.0}}
