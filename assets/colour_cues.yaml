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
# Force on rigid parts (Jourdes 2022, section 4.3.2): a part keeps its own colour up to
# onset_fraction of full_force, then blends linearly into colour, reached at full_force. An
# exercise's cues block sets full_force (instrument_force_warning, dome_force_warning).
instrument_force:
  # The jaws of an instrument, by its contact force: the thread's contact impulses over the step
  # plus the penalty force of the obstacles it overlaps (engine/rigid/instrument_collision.h).
  enabled: true
  full_force: 5.0          # [N]
  onset_fraction: 0.5
  colour: [1.00, 0.50, 0.05]   # orange
obstacle_force:
  # The dome, an eyelet or any static shape, by the penalty force of the instruments on it: tinted
  # from the first touch, back to its own colour when the collision is resolved.
  enabled: true
  full_force: 2.0          # [N]
  onset_fraction: 0.0
  colour: [1.00, 0.42, 0.70]   # pink
needle_load:
  # A needle by its load over its breakage load: red in full at breakage (a fraction of 1).
  enabled: true
  onset_fraction: 0.8
  colour: [0.92, 0.06, 0.04]
thread_colours:
  default: [0.46, 0.22, 0.78]           # violet, like dyed vicryl
  vicryl-3-0: [0.46, 0.22, 0.78]
  paper-vicryl-3-0: [0.40, 0.20, 0.70]
shape_colour: [0.32, 0.52, 0.82]        # rigid obstacles: the blue of a training dome
instrument_colour: [0.74, 0.76, 0.79]   # jaws: steel
shaft_colour: [0.24, 0.25, 0.27]        # instrument shafts: dark, as on a da Vinci
needle_colour: [0.82, 0.83, 0.86]       # a needle under no load
floor_colour: [0.20, 0.36, 0.36]        # surgical drape green
background_top: [0.09, 0.11, 0.14]
background_bottom: [0.24, 0.28, 0.32]
left_target_colour: [0.20, 0.80, 0.95]
right_target_colour: [0.98, 0.60, 0.20]
