duration: 1.0
thread:
  material: vicryl-3-0
  length: 0.1
  segments: 10
  shape: { type: points, points: [[0, 0, 0]] }
