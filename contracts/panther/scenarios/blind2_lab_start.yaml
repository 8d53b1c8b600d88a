description: The robot starts parked at the lab entrance (facing north); nobody around; every waypoint reachable.
start: {waypoint: lab_entrance}
horizon_s: 200
