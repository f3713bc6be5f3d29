# Suture needle presets, SI units. A circular needle is given by its length along the curve
# (point to swage, the catalogue's "needle length"; mrcophth.com needle anatomy, CSV row
# needle_length_def), the fraction of a circle it spans and its wire diameter.
# Radius = length / (2 pi fraction), chord = 2 radius sin(pi fraction).

# Ethicon SH-1: 22 mm, 1/2 circle, taper point (ICRC catalogue: 3-0 Vicryl 1/2-21.8 mm round,
# ref 311; CSV row needle_SH1): radius 7.0 mm, chord 14.0 mm.
SH-1:
  length: 0.022
  circle_fraction: 0.5
  # Assumption: the shared data gives no wire diameter (catalogues quote it in mils). 0.4 mm
  # (about 16 mil) is typical of taper needles sold with 3-0 sutures; to be confirmed.
  wire_diameter: 0.4e-3
