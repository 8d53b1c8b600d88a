# probe6 scenario (suites/probe6/README.md)
{description: Nobody around and every waypoint reachable (only the chair that always stands by the lab)., horizon_s: 300}
