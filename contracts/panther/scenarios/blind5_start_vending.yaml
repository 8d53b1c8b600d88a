description: The robot starts at the vending machines; nobody around.
start: {waypoint: vending_machine}
horizon_s: 200
