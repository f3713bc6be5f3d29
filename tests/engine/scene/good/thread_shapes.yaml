# Straight, helix and points initial shapes (knots.yaml has the knots), apart from each other.
duration: 0.1
threads:
  - material: vicryl-3-0
    length: 0.05
    segments: 10
    shape: { type: straight, start: [0, 0, 0.01], direction: [0, 1, 0] }
  - material: vicryl-3-0
    length: 0.12
    segments: 40
    shape:
      type: helix
      start: [0.01, 0, 0]
      axis: [1, 0, 0]
      radius: 0.004
      pitch: 0.0015
  - material: vicryl-3-0
    length: 0.03
    segments: 3
    shape: { type: points, points: [[0, 0, 0.05], [0.01, 0, 0.05], [0.01, 0.01, 0.05], [0.01, 0.01, 0.06]] }
