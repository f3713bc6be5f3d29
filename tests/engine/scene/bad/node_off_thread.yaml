# 10 segments have nodes 0..10 (or -11..-1).
duration: 1.0
thread:
  material: vicryl-3-0
  length: 0.12
  segments: 10
loads:
  - { node: 11, force: [0, 0, -1] }
