description: >-
  Two people walk up to the NRG entrance in front of the robot, at 10 s (north-east) and at
  45 s (east); each leaves 6 s after the robot first sees them.
horizon_s: 160
people:
  - {id: first_caller, at: [5.0, 2.0], appear: {at: 10.0}, leave: {after_seen: 6.0}}
  - {id: second_caller, at: [7.0, 0.5], appear: {at: 45.0}, leave: {after_seen: 6.0}}
