# Suture material presets, SI units (m, Pa, kg/m^3, N). A scene picks one with
# `material: NAME` and may change single fields with `material_overrides: {...}`.
# Every preset gives all six fields.

# Vicryl (polyglactin 910, braided synthetic absorbable), USP size 3-0.
vicryl-3-0:
  # USP <861> suture diameter: size 3-0 is 0.200-0.249 mm (EP metric 2); the upper bound.
  diameter: 0.25e-3
  collision_diameter: 0.25e-3
  # Young's modulus, Poisson ratio and density: the design values of /work/shared/DESIGN.md
  # (materials table); the reference table cites no measurement for them. For scale, Naleway
  # et al. 2015 (J Biomed Mater Res B 103:735) measured initial moduli of 3-0 absorbable
  # sutures up to 9.32 GPa (rapid polyglactin 910).
  young_modulus: 7.0e9
  poisson_ratio: 0.35
  density: 1530
  # USP monograph "Absorbable Surgical Suture", knot-pull tensile strength, minimum average
  # for synthetic absorbable size 3-0: 1.77 kgf = 17.4 N. The project's compiled table
  # (/work/shared/data/reference/suturing_reference_values.csv, row usp_kp_synabs_recall)
  # lists this value as a recollection still to be confirmed against the monograph (its
  # row usp_kp_3-0_tx, a code transcription of unstated suture class, gives 9.32 N).
  # Measured failure loads lie above this minimum: Naleway et al. 2015, J Biomed Mater
  # Res B 103:735, report 3-0 absorbable knotted failure loads up to 34.3 N.
  rupture_force: 17.4

# The inflated set of the reference paper (Jourdes et al. 2022): a 1.5 mm mechanical
# diameter for the beam stiffness and mass, a thin 0.4 mm diameter for contacts, and a
# lower modulus. Use it to reproduce the paper's figures, not for real sutures.
paper-vicryl-3-0:
  diameter: 1.5e-3
  collision_diameter: 0.4e-3
  young_modulus: 3.0e9
  poisson_ratio: 0.35
  density: 1530
  # Same rupture threshold as vicryl-3-0 (USP 3-0 knot-pull minimum, see above).
  rupture_force: 17.4
