# Rupture of a thread pulled by an instrument.
# Checks: the rupture threshold and the split of a thread. A vicryl-3-0 thread, 0.12 m in 40
# segments, hangs from a clamp; its lower end is held by a driven node (an instrument) that
# pulls it down at 2 cm/s. With the real axial compliance (C = L / (E A)) the tension rises as
# E A times the strain. vicryl-3-0 breaks at 17.4 N (USP 3-0 knot-pull minimum, see
# assets/materials.yaml).
# Analytic answer: the strain reaches 17.4 / 343.61 = 5.06% (6.08 mm) at t = 0.30 s; the top
# segment, which also carries the thread's weight, breaks: one break event at segment 0, after
# which the upper piece hangs from the clamp and the lower from the instrument, both slack.
name: rupture
time_step: 1.0e-3
duration: 0.6
gravity: [0, 0, -9.81]
solver:
  damping_mass: 1.0
thread:
  material: vicryl-3-0
  length: 0.12
  segments: 40
  start: [0, 0, 0]
  direction: [0, 0, -1]
  compliant: true
clamps:
  - { node: first, position: true, rotation: true }
drives:
  - { node: last, keyframes: [ [0.0, 0, 0, -0.12], [1.0, 0, 0, -0.14] ] }
