description: The robot starts at the kitchen entrance; nobody around.
start:
  waypoint: kitchen_entrance
horizon_s: 300
