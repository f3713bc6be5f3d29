# Falling thread pendulum (Jourdes et al. 2022, Figure 6).
# Checks: dynamics with the length constraint. A vicryl-3-0 thread, 0.12 m in 40 segments,
# starts horizontal along +x; its first node is pinned (position only, free to rotate) and it
# swings down under gravity.
# Analytic answer: the length is kept, so the relative elongation of every segment stays
# near zero (rigid constraint), the free end stays within L = 0.12 m of the pin, and with no
# damping the total energy does not grow.
name: pendulum
time_step: 1.0e-3
duration: 1.0
gravity: [0, 0, -9.81]
thread:
  material: vicryl-3-0
  length: 0.12
  segments: 40
  start: [0, 0, 0]
  direction: [1, 0, 0]
clamps:
  - { node: first, position: true, rotation: false }
