# An exercise config naming an eyelet that the geometry does not have.
exercise: frs-dome-knot
geometry: ../../../../assets/meshes/frs-dome/geometry.yaml
eyelets: [top-left, middle]
needle: SH-1
thread: {material: vicryl-3-0, length: 0.15, segments: 60}
