# Hanging thread stretched by a 15 N load.
# Checks: the length constraint and the tension it carries. A vicryl-3-0 thread, 0.12 m in
# 40 segments, hangs down (-z) from a clamp at the origin under gravity; a force of 15 N
# pulls its free end down, ramped up over 0.2 s; mass damping settles it.
# Analytic answer: with the rigid constraint (default) the relative elongation stays below
# 1e-4 and the tension is 15 N plus the thread's weight below each segment (8.8e-5 N in all).
# With --set thread.compliant=true the constraint compliance L/(EA) gives the real axial
# strain F/(EA) = 15 / 343.61 = 4.366e-2 (EA = 7e9 * pi * (0.125e-3)^2 = 343.61 N).
name: stretch-15n
time_step: 1.0e-3
duration: 1.0
gravity: [0, 0, -9.81]
solver:
  damping_mass: 1.0
thread:
  material: vicryl-3-0
  length: 0.12
  segments: 40
  start: [0, 0, 0]
  direction: [0, 0, -1]
clamps:
  - { node: first, position: true, rotation: true }
loads:
  - { node: last, force: [0, 0, -15], ramp: 0.2 }
