description: The robot starts at the kitchen entrance (facing its heading); nobody around, every waypoint reachable.
start: {waypoint: kitchen_entrance}
horizon_s: 300
