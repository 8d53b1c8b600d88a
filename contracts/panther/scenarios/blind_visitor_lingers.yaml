description: >-
  A person walks up ahead of the robot (in view of the NRG entrance) after 4 s and stays for a
  minute; the episode ends at 45 s.
horizon_s: 45
people:
  - {id: lingerer, at: [5.0, 1.5], appear: {at: 4.0}, leave: {after: 60.0}}
