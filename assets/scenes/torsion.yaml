# Torsion of a straight thread (quasi-static).
# Checks: the torsional stiffness of the beam elements. A vicryl-3-0 thread, L = 0.05 m,
# clamped at the origin (position and rotation), lies along +x without gravity; a torque
# T = 1e-7 N m about the thread axis acts at the free end.
# Analytic answer: twist angle of the free end phi = T L / (G J), with G = E / (2 (1 + nu))
# = 2.5926e9 Pa and J = pi d^4 / 32 = 3.835e-16 m^4, so G J = 9.9425e-7 N m^2 and
# phi = 5.0289e-3 rad.
name: torsion
time_step: 1.0e-2
duration: 1.0
gravity: [0, 0, 0]
solver:
  quasi_static: true
thread:
  material: vicryl-3-0
  length: 0.05
  segments: 10
  start: [0, 0, 0]
  direction: [1, 0, 0]
clamps:
  - { node: first, position: true, rotation: true }
loads:
  - { node: last, torque: [1.0e-7, 0, 0] }
