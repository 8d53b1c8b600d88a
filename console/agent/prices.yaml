# What a model's tokens cost, in US dollars per million tokens (console/agent/modelcall.py, cost_of).
# The Anthropic list prices when this was written: edit them to what you pay. A model is matched by
# the longest key its id starts with; a model not listed has no known cost (reported as null).
# cache_write is the price of a 5-minute cache write.
claude-sonnet-4:
  input: 3.0
  output: 15.0
  cache_read: 0.30
  cache_write: 3.75
claude-opus-4-5:
  input: 5.0
  output: 25.0
  cache_read: 0.50
  cache_write: 6.25
claude-opus-4-6:
  input: 5.0
  output: 25.0
  cache_read: 0.50
  cache_write: 6.25
claude-haiku-4-5:
  input: 1.0
  output: 5.0
  cache_read: 0.10
  cache_write: 1.25
