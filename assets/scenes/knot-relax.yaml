# A loosely pre-tied overhand knot in the real thread, relaxed into a loose knot (the set-up of
# Jourdes 2022, Figure 9, before the pull).
# A vicryl-3-0 thread, 6 cm in 120 segments (0.5 mm, four thread diameters), starts as a 5 mm
# overhand knot with 0.75 mm between its strands and tails along -z and +z, pulled with 0.1 N
# at each end. The real thread is stiff in bending (E I = 1.3e-6 N m^2): given as it is, the knot
# would spring open in the first step. shape_relax_time starts it stress-free in that shape and
# relaxes its rest shape to straight over 0.4 s; strong damping makes it a settling run.
# Checks: tests/engine/solver/knot_test.cpp (still a left trefoil, strands held apart by
# self-contact, self-penetration within 10% of the radius).
name: knot-relax
time_step: 1.0e-3
duration: 0.6
gravity: [0, 0, 0]
solver:
  damping_mass: 100
thread:
  material: vicryl-3-0
  length: 0.06
  segments: 120
  shape: { type: overhand_knot, size: 0.005, clearance: 0.75e-3 }
  shape_relax_time: 0.4
loads:
  - { node: first, force: [0, 0, -0.1] }
  - { node: last, force: [0, 0, 0.1] }
