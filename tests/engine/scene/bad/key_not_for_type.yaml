# ring_radius belongs to a torus, not a sphere.
duration: 1.0
thread: { material: vicryl-3-0, length: 0.1, segments: 10 }
obstacles:
  - type: sphere
    radius: 0.002
    ring_radius: 0.01
