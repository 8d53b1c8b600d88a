description: >-
  Nobody is around at first. 24 s into the episode a person steps up 2 m in front of the kitchen
  entrance waypoint (south of it, where the robot faces when it stands there) and stays 30 s.
  A robot that reached the kitchen entrance and lingered there long enough sees them; one that
  already left for the west does not (they are behind it).
horizon_s: 150
people:
  - {id: cook, at: {waypoint: kitchen_entrance, offset: [0.0, -2.0]}, appear: {at: 24.0}, leave: {after: 30.0}}
