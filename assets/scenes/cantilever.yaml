# Cantilever under a tip load, large deflection (quasi-static).
# Checks: bending of the beam elements against the elastica. A vicryl-3-0 thread, L = 0.05 m,
# clamped at the origin (position and rotation), lies along +x without gravity; a dead load P
# acts downwards at the tip. EI = 7e9 * pi * (0.125e-3)^4 / 4 = 1.3422e-6 N m^2, and
# P = EI / L^2 = 5.369e-4 N gives the load parameter P L^2 / (E I) = 1.
# Analytic answer (elastica, Bisshopp & Drucker 1945): the tip comes to rest at
# x = 0.94357 L = 0.047179 m, z = -0.30172 L = -0.015086 m.
name: cantilever
time_step: 1.0e-2
duration: 2.0
gravity: [0, 0, 0]
solver:
  quasi_static: true
thread:
  material: vicryl-3-0
  length: 0.05
  segments: 20
  start: [0, 0, 0]
  direction: [1, 0, 0]
clamps:
  - { node: first, position: true, rotation: true }
loads:
  - { node: last, force: [0, 0, -5.369e-4] }
