description: >-
  A backpack lies west of the NRG entrance, behind the robot at its start heading (east), within
  4 m; it is out of range from the lab entrance.
horizon_s: 200
things:
  - {id: dropped_backpack, class: backpack, at: [-4.0, -1.0]}
