description: >-
  Once the robot has reached the lab entrance, a person stands in the corridor just west of
  the NRG entrance, off to its south side; they leave 10 s after the robot first sees them.
horizon_s: 200
people:
  - {id: guest, at: [-1.0, -1.2], appear: {near: lab_entrance, within: 1.0}, leave: {after_seen: 10.0}}
