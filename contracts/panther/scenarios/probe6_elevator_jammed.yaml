# probe6 scenario (suites/probe6/README.md)
description: 'The way to the elevator is blocked: every Navigate to it aborts after 3 s of driving.'
horizon_s: 200
navigation:
  blocked: [elevator]
  fail_after_s: 3.0
