duration: 1.0
thread:
  material: vicryl-3-0
  length: -0.12
  segments: 10
