# probe6 scenario (suites/probe6/README.md)
description: The robot starts at the lab entrance (not at home); nobody around.
start: {waypoint: lab_entrance}
horizon_s: 200
