# Colour cues of the renderer (suturesim run --cues FILE.yaml). Colours are sRGB in [0, 1].
# These are the built-in defaults; a file needs only the fields it changes.
tension:
  # Jourdes 2022, section 3.5 and Figure 5: the thread keeps its own colour while slack, turns
  # warning_colour at warning_fraction of its material's rupture force, and blends linearly into
  # rupture_colour at rupture. A broken piece is slack and shows its own colour again.
  enabled: true
  warning_fraction: 0.5
  warning_colour: [1.00, 0.84, 0.10]
  rupture_colour: [0.92, 0.06, 0.04]
thread_colours:
  default: [0.46, 0.22, 0.78]           # violet, like dyed vicryl
  vicryl-3-0: [0.46, 0.22, 0.78]
  paper-vicryl-3-0: [0.40, 0.20, 0.70]
shape_colour: [0.32, 0.52, 0.82]        # rigid obstacles: the blue of a training dome
floor_colour: [0.20, 0.36, 0.36]        # surgical drape green
background_top: [0.09, 0.11, 0.14]
background_bottom: [0.24, 0.28, 0.32]
left_target_colour: [0.20, 0.80, 0.95]
right_target_colour: [0.98, 0.60, 0.20]
