description: Nobody around; every waypoint reachable.
horizon_s: 300
