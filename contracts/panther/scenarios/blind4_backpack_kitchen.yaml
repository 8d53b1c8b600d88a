description: A backpack lies on the floor just south of the kitchen entrance (in view of a robot standing there).
horizon_s: 150
things:
- id: left_bag
  class: backpack
  at:
  - 8.0
  - -4.0
