description: >-
  At 30 s a person appears in the corridor east of the NRG entrance and leaves 15 s after the
  robot first sees them.
horizon_s: 150
people:
  - {id: walker, at: [3.0, 0.9], appear: {at: 30.0}, leave: {after_seen: 15.0}}
