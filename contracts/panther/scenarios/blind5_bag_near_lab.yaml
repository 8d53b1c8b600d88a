description: >-
  The robot starts at the lab entrance facing the lab (north); a backpack lies in the corridor
  to its south-east, out of view until it turns.
start: {waypoint: lab_entrance}
horizon_s: 120
things:
  - {id: lost_bag, class: backpack, at: [6.5, 1.5]}
