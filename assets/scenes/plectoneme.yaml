# Plectoneme (Jourdes 2022, Figure 7): twisting one clamped end of a slack thread.
# A vicryl-3-0 thread, 5 cm in 100 segments, is clamped at its first node; its last node keeps
# its orientation clamped but turns about the thread axis at 4 rad/s while it is driven 2 cm
# towards the first over 1 s, so the thread is slack by 40%. The twist builds up until the
# thread buckles (after about 3.5 s, 2.2 turns) and winds round itself: self-contacts appear and
# the writhe jumps from about 0.4 to above 1. A 0.1 mN side load on the middle node picks the
# direction of the buckle. No gravity.
# Checks: tests/engine/solver/plectoneme_test.cpp (contacts, writhe, self-penetration).
name: plectoneme
time_step: 1.0e-3
duration: 5.0
gravity: [0, 0, 0]
solver:
  damping_mass: 5.0
thread:
  material: vicryl-3-0
  length: 0.05
  segments: 100
  start: [0, 0, 0]
  direction: [1, 0, 0]
clamps:
  - { node: first, position: true, rotation: true }
  - { node: last, position: false, rotation: true, spin: [4, 0, 0] }
drives:
  - { node: last, keyframes: [ [0.0, 0.05, 0, 0], [1.0, 0.03, 0, 0] ] }
loads:
  - { node: 50, force: [0, 1.0e-4, 0] }
