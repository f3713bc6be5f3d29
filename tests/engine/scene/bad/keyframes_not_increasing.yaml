duration: 1.0
thread:
  material: vicryl-3-0
  length: 0.12
  segments: 10
drives:
  - node: last
    keyframes:
      - [0.0, 0.12, 0, 0]
      - [0.5, 0.12, 0, -0.01]
      - [0.5, 0.12, 0, -0.02]
