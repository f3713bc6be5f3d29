# Five problems; all of them must be reported.
time_step: 0
duration: -1
colour: red
thread:
  material: vicryl-3-0
  length: 0.12
  segments: 10
  length_constraint: spline
clamps:
  - { node: -12 }
