description: >-
  A backpack lies by the vending machines; its owner comes back for it at 35 s, a little to the
  left of it, and leaves 8 s after the robot first sees them.
horizon_s: 150
things:
  - {id: forgotten_bag, class: backpack, at: [12.4, 4.5]}
people:
  - {id: owner, at: [11.2, 5.0], appear: {at: 35.0}, leave: {after_seen: 8.0}}
