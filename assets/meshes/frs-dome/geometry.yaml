# FRS dome and the eyelets of its knot-tying task, in metres (dome frame: z up, origin at the
# centre of the hemisphere's base circle on the base plate's top face; the trainee looks from -y).
# Sources and assumptions for every value: README.md beside this file.
# After a change run `cmake --build build --target frs_dome_meshes` and commit the OBJ files.
dome:
  outer_diameter: 0.180   # frsurgery.org final physical training model (CSV row frs_dome_diameter)
  wall_thickness: 0.003   # assumption
  base_diameter: 0.240    # assumption
  base_thickness: 0.006   # assumption
  segments: 96            # tessellation: 3.75 degrees around z
  rings: 24               # tessellation: 3.75 degrees from the pole to the rim

# The knot-tying task: two eyelets that the suture passes through and the knot approximates.
# Positions, ring and wire radii are assumptions. A pair faces each other along x.
eyelets:
  - name: top-left
    offset: [-0.011, 0.0]   # horizontal position from the dome axis [m]
    height: 0.004           # ring centre above the dome surface [m]
    ring_radius: 0.003      # centreline radius [m]
    tube_radius: 0.0006     # wire radius [m]
  - name: top-right
    offset: [0.011, 0.0]
    height: 0.004
    ring_radius: 0.003
    tube_radius: 0.0006
  - name: front-left
    offset: [-0.011, -0.045]
    height: 0.0035
    ring_radius: 0.0025
    tube_radius: 0.0005
  - name: front-right
    offset: [0.011, -0.045]
    height: 0.0035
    ring_radius: 0.0025
    tube_radius: 0.0005
