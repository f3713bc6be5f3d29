# Every obstacle type and every contact key; the mesh path is relative to this file's directory.
duration: 0.1
contact:
  enabled: true
  self_contact: false
  polyline: true
  tolerance: 1.0e-5
  margin: 2.0e-4
  thread_friction: 0.25
  stabilization: 0.5
obstacles:
  - type: sphere
    position: [0, 0, -0.01]
    radius: 0.004
  - type: capsule
    position: [0.02, 0, 0]
    axis: [1, 0, 0]
    radius: 0.002
    half_length: 0.01
    friction: 0.4
  - type: cylinder
    position: [0, 0.03, 0]
    axis: [0, 1, 0]
    radius: 0.005
    half_length: 0.02
    friction: 0.3
  - type: plane
    position: [0, 0, -0.05]
    axis: [0, 0, 2]
  - type: torus
    position: [0.05, 0, 0]
    axis: [0, -1, 0]
    radius: 0.001
    ring_radius: 0.01
  - type: mesh
    mesh: tetra.obj
    scale: 0.001
    position: [0, 0, 0.02]
    twist: 90
    friction: 0.2
thread:
  material: vicryl-3-0
  length: 0.05
  segments: 10
  shape: { type: helix, start: [0, 0, 0], axis: [0, 0, 1], radius: 0.003, pitch: 0.002 }
