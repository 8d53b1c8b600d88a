description: >-
  A person stands just north of the vending machine from 55 s to 60 s (in view of a robot standing
  at the vending machine; out of view of one driving along the corridor). Horizon 130 s.
horizon_s: 130
people:
  - {id: snacker, at: [12.0, 5.0], appear: {at: 55.0}, leave: {at: 60.0}}
