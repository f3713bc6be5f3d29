duration: 1.0
threads:
  - material: vicryl-3-0
    length: 0.1
    segments: 10
    shape:
      type: spiral
      radius: 0.01
