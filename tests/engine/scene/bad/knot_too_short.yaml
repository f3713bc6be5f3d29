# A 2 cm thread cannot tie a 1 cm overhand knot.
duration: 1.0
thread:
  material: vicryl-3-0
  length: 0.02
  segments: 10
  shape:
    type: overhand_knot
    size: 0.01
