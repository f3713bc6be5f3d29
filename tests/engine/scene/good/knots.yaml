# Overhand knots: one with a clearance, one with the default (3 collision diameters).
duration: 0.1
threads:
  - material: vicryl-3-0
    length: 0.2
    segments: 60
    shape: { type: overhand_knot, center: [0, 0, 0.05], size: 0.012, clearance: 0.001 }
  - material: vicryl-3-0
    length: 0.2
    segments: 60
    shape: { type: overhand_knot, size: 0.012 }
