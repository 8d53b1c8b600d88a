description: Nobody around, every waypoint reachable (blind5's plain tours); the lab chair stands by the lab entrance as always.
horizon_s: 300
