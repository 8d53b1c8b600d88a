description: The robot starts at the vending machine; nobody around.
start:
  waypoint: vending_machine
horizon_s: 300
