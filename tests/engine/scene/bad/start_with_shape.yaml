duration: 1.0
thread:
  material: vicryl-3-0
  length: 0.1
  segments: 10
  start: [0, 0, 0]
  shape: { type: straight, direction: [0, 1, 0] }
