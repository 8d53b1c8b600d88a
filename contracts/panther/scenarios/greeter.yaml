description: >-
  Two visitors arrive at the NRG entrance: the first after 5 s, north-east of the robot; the
  second at 60 s, south-east (the robot is away on a tour then). Each leaves 40 s after arriving.
horizon_s: 220
people:
  - {id: first_visitor, at: [2.5, 2.4], appear: {at: 5.0}, leave: {after: 40.0}}
  - {id: second_visitor, at: [3.0, -2.4], appear: {at: 60.0}, leave: {after: 60.0}}
