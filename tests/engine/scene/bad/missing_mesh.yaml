duration: 1.0
thread: { material: vicryl-3-0, length: 0.1, segments: 10 }
obstacles:
  - type: mesh
    scale: 0.001
    mesh: meshes/no_such_mesh.obj
