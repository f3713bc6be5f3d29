duration: 1.0
thread:
  material: catgut-9-0
  length: 0.12
  segments: 10
