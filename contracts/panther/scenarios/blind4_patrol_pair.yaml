description: One person stands in the corridor between the lab and the kitchen from the start; a second steps into the corridor
  west of the east hallway once the robot has first reached it. Each leaves 6 s after the robot first sees them.
horizon_s: 250
people:
- id: first_person
  at:
  - 10.0
  - 0.5
  leave:
    after_seen: 6.0
- id: second_person
  at:
  - 14.0
  - -0.5
  appear:
    near: hallway_east
    within: 0.6
  leave:
    after_seen: 6.0
