description: >-
  30 s into the episode a person walks up 2 m in front of the vending machine (north of it, in
  view of a robot standing at the waypoint) and leaves 20 s later.
horizon_s: 150
people:
  - {id: snacker, at: {waypoint: vending_machine, offset: [0.3, 2.0]}, appear: {at: 30.0}, leave: {after: 20.0}}
