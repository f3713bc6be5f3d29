# Knot tightening (Jourdes 2022, Figure 9): the loose overhand knot of knot-relax.yaml, in the
# real vicryl-3-0 thread (6 cm, 120 segments of 0.5 mm), settles for 0.6 s under 0.1 N per end,
# then the pull on both ends rises to 10 N over 2 s and is held for 0.3 s.
# Stiffness-proportional damping (damping_stiffness, 10 ms) makes the tightening a settling run.
# The thread weighs 4.5 mg: its steps are quasi-static, and an undamped implicit step jumps onto
# the linearised equilibrium whatever h is (segments in the knot turned 0.35 rad a step at h and
# at h/16 alike), chattering until the knot came undone at 0.6 N. With it each step goes
# h / (h + 10 ms) of the way, which the linearisation follows.
# Checks: tests/engine/solver/knot_test.cpp (still a left trefoil at 10 N, self-penetration
# within 10% of the radius, no NaN, kinetic energy decaying once the pull is held).
name: knot-tighten
time_step: 1.0e-3
duration: 2.9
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
loads:
  - { node: first, force: [0, 0, -0.1] }
  - { node: last, force: [0, 0, 0.1] }
  - { node: first, force: [0, 0, -9.9], ramp: 2.0, ramp_start: 0.6 }
  - { node: last, force: [0, 0, 9.9], ramp: 2.0, ramp_start: 0.6 }
