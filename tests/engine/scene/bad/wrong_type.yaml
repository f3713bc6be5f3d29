# A word where a number goes.
duration: 1.0
thread:
  material: vicryl-3-0
  length: abc
  segments: 10
