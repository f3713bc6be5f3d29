# Fast pull (issue 3): the loose overhand knot of knot-tighten.yaml, its tail ends held where the
# knot starts (z = -17.52 mm and +19.19 mm), relaxes for 0.6 s; then both ends are dragged apart
# along the tails at 0.5 m/s for 12 ms (6 mm each: a little further than 0.1 N pulls them) and held.
# Checks: tests/engine/solver/knot_test.cpp (no NaN, no tunnelling: still the same knot, the
# strands' centrelines never closer than one radius, back within 10% of it once held).
name: knot-fast-pull
time_step: 1.0e-3
duration: 0.72
gravity: [0, 0, 0]
solver:
  damping_mass: 100
  damping_stiffness: 0.01
thread:
  material: vicryl-3-0
  length: 0.06
  segments: 120
  shape: { type: overhand_knot, size: 0.005, clearance: 0.75e-3 }
  shape_relax_time: 0.4
drives:
  - { node: first, keyframes: [ [0.0, 0.000833333, 0.00166667, -0.0175217], [0.6, 0.000833333, 0.00166667, -0.0175217], [0.612, 0.000833333, 0.00166667, -0.0235217] ] }
  - { node: last, keyframes: [ [0.0, 0.000833333, 0.00166667, 0.0191883], [0.6, 0.000833333, 0.00166667, 0.0191883], [0.612, 0.000833333, 0.00166667, 0.0251883] ] }
