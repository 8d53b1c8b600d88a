# probe6 scenario (suites/probe6/README.md)
description: The robot starts at the vending machine (not at home); nobody around.
start: {waypoint: vending_machine}
horizon_s: 200
