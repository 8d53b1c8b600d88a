# How a model service's trouble is said to the operator (console/agent/modelcall.py). Data: edit freely.
# Placeholders in braces are filled in; no other braces are special.

# The line shown live while a failed model call waits for its next try.
retry: "{service} {trouble}, retrying in {wait} s ({attempt}/{attempts})"

# The trouble, by the service's error type first, then by HTTP status.
error_types:
  overloaded_error: overloaded
  rate_limit_error: rate limited
  api_error: failing (internal error)
  timeout_error: timed out
statuses:
  408: timed out
  409: busy (conflict)
  429: rate limited
  500: failing (internal error)
  502: unreachable behind its gateway (502)
  503: busy (503)
  504: too slow behind its gateway (504)
  529: overloaded
other_status: "answered {status}"
connection: dropped the connection

# Appended to the last error when the call gives up.
gave_up: " (gave up after {tries} tries)"
no_time: " (no time left for another try within the {seconds} s limit of a model call; {tries} tries)"

# The whole call took longer than its limit.
# {tries} is empty after one try, else "; N tries".
deadline: "{service} did not answer within {seconds} s (the limit of one model call, --model-timeout{tries})"
# Appended to that when an earlier try failed: what the service said last.
after: "; before that: {trouble}"
