description: Nobody around; the robot starts at the lab entrance (facing north) instead of home.
start: {waypoint: lab_entrance}
horizon_s: 300
