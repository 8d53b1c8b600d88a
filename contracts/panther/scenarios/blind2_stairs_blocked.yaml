description: The staircase cannot be reached; every Navigate to it aborts after 3 s of driving. Nobody around.
horizon_s: 200
navigation:
  blocked: [staircase]
  fail_after_s: 3.0
