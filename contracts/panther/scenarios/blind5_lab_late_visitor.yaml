description: >-
  A visitor comes to the lab entrance only at 45 s and stays half a minute: too late for a robot
  that waits there 20 s. The episode is over at 62 s.
horizon_s: 62
people:
  - {id: late_visitor, at: [4.2, 5.0], appear: {at: 45.0}, leave: {after: 30.0}}
