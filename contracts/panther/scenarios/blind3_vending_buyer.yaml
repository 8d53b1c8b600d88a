description: >-
  At 30 s a person comes to the vending machine, in view of a robot standing at the vending
  machine waypoint (north heading) but not straight ahead; they leave 8 s after being first seen.
horizon_s: 240
people:
  - {id: buyer, at: [13.2, 5.5], appear: {at: 30.0}, leave: {after_seen: 8.0}}
