# Two threads in a `threads:` list, each with its own clamps, loads, masses and drives, and a
# material override; every solver key and every thread key but shape appears at least once in this
# file (obstacles.yaml, thread_shapes.yaml and knots.yaml have the obstacle, contact and shape keys).
name: two-threads
time_step: 2.0e-3
duration: 0.5
gravity: [0, 0, -9.81]
solver:
  method: gauss_seidel
  iterations: 50
  tolerance: 1.0e-8
  stabilization: 0.5
  damping_mass: 0.1
  damping_stiffness: 1.0e-4
  quasi_static: false
  constraint_work: false
threads:
  - length: 0.1
    segments: 10
    material: vicryl-3-0
    start: [0, 0, 0]
    direction: [1, 0, 0]
    length_constraint: chord
    compliant: true
    clamps:
      - { node: first, position: true, rotation: false }
    loads:
      - { node: last, force: [0, 0, -1], torque: [0.001, 0, 0], ramp: 0.1 }
  - length: 0.2
    segments: 8
    material: paper-vicryl-3-0
    material_overrides: { young_modulus: 1.0e9, rupture_force: 30 }
    start: [0, 0.05, 0]
    direction: [0, 0, -2]
    length_constraint: none
    point_masses:
      - { node: -2, mass: 0.001 }
    drives:
      - node: 0
        keyframes:
          - [0.0, 0, 0.05, 0]
          - [0.5, 0, 0.05, 0.01]
