description: The lab entrance cannot be reached; every Navigate to it aborts after 3 s of driving.
horizon_s: 120
navigation:
  blocked: [lab_entrance]
  fail_after_s: 3.0
