# Four bad contact values.
duration: 1.0
thread: { material: vicryl-3-0, length: 0.1, segments: 10 }
contact:
  enabled: maybe
  tolerance: -1.0e-5
  margin: 1.0e-4
  thread_friction: -0.1
  stabilization: 1.5
