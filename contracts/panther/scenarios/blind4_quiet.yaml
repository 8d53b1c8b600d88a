description: Nobody around; every waypoint reachable (the lab chair stands where it always does).
horizon_s: 300
