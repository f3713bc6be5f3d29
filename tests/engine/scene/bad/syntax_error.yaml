# A flow sequence that is never closed.
duration: 1.0
gravity: [0, 0, -9.81
thread:
  length: 0.12
