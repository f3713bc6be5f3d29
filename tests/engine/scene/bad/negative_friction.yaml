duration: 1.0
thread: { material: vicryl-3-0, length: 0.1, segments: 10 }
obstacles:
  - type: plane
    friction: 0.2
  - { type: sphere, radius: 0.01, friction: -0.1 }
