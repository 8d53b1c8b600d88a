description: After 10 s a person appears in the corridor ahead of the robot (in view) and leaves 20 s later.
horizon_s: 120
people:
  - {id: visitor, at: [5.0, -0.5], appear: {at: 10.0}, leave: {after: 20.0}}
