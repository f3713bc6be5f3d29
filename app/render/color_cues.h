#pragma once
// Colour cues as data: the thread's own colours per material, the tension gradient and its
// thresholds (Jourdes 2022, section 3.5 and Figure 5), the force cues on rigid parts (section
// 4.3.2: instrument tips, the dome and eyelets, the needle), and the scene's palette. Loaded from YAML
// (assets/colour_cues.yaml documents every field) or built in code; nothing here is in a shader.

#include <array>
#include <map>
#include <optional>
#include <string>

namespace app {

using Rgb = std::array<float, 3>;  ///< sRGB, each in [0, 1]

// Slack below warningFraction of the rupture force: the thread's own colour. From there up to
// rupture: warningColor blending linearly into ruptureColor. A broken piece carries ~0 tension
// and so goes back to its own colour by itself.
struct TensionCue {
  bool enabled = true;
  double warningFraction = 0.5;  ///< of the material's rupture force [-]
  Rgb warningColor{1.00f, 0.84f, 0.10f};
  Rgb ruptureColor{0.92f, 0.06f, 0.04f};
};

// A load on a rigid part as colour (Jourdes 2022, section 4.3.2): the part's own colour up to
// onsetFraction of fullLoad, then blending linearly into `color`, reached in full at fullLoad and
// kept above it. With onsetFraction 0 any load tints the part; none leaves it its own colour.
struct LoadCue {
  bool enabled = true;
  double fullLoad = 1;         ///< where the colour is `color` in full [N, or a fraction for the needle]
  double onsetFraction = 0.5;  ///< of fullLoad, where the blending starts [-]
  Rgb color{1.00f, 0.50f, 0.05f};
};

struct ColorCues {
  TensionCue tension;
  // The jaws by their instrument's contact force (thread contacts and obstacle penalty) [N]:
  // silver, orange from half an exercise's instrument_force_warning (5 N) to all of it.
  LoadCue instrumentForce{true, 5.0, 0.5, {1.00f, 0.50f, 0.05f}};
  // The dome, eyelets and other obstacles by the instruments' penalty force on them [N]: tinted
  // from the first touch, pink at an exercise's dome_force_warning (2 N).
  LoadCue obstacleForce{true, 2.0, 0.0, {1.00f, 0.42f, 0.70f}};
  // A needle by its load over its breakage load [-]: red from 0.8 of it to breakage (fullLoad 1).
  LoadCue needleLoad{true, 1.0, 0.8, {0.92f, 0.06f, 0.04f}};
  Rgb defaultThread{0.46f, 0.22f, 0.78f};                 ///< violet, like dyed vicryl
  std::map<std::string, Rgb> threadColors{{"vicryl-3-0", {0.46f, 0.22f, 0.78f}},
                                          {"paper-vicryl-3-0", {0.40f, 0.20f, 0.70f}}};
  Rgb shapeColor{0.32f, 0.52f, 0.82f};     ///< rigid obstacles: the blue of a training dome
  Rgb instrumentColor{0.74f, 0.76f, 0.79f};  ///< jaws: steel
  Rgb shaftColor{0.24f, 0.25f, 0.27f};       ///< instrument shafts: dark, as on a da Vinci
  Rgb needleColor{0.82f, 0.83f, 0.86f};      ///< a needle under no load
  Rgb floorColor{0.20f, 0.36f, 0.36f};     ///< surgical drape green
  Rgb backgroundTop{0.09f, 0.11f, 0.14f};
  Rgb backgroundBottom{0.24f, 0.28f, 0.32f};
  Rgb leftTargetColor{0.20f, 0.80f, 0.95f};
  Rgb rightTargetColor{0.98f, 0.60f, 0.20f};

  const Rgb& threadColor(const std::string& material) const;
};

// The colour of thread carrying `tension` [N] of a material that breaks at `rupture` [N].
Rgb tensionColor(const TensionCue& cue, const Rgb& own, double tension, double rupture);

// The colour of a part of colour `own` under `load` (Jourdes 2022, section 4.3.2).
Rgb loadColor(const LoadCue& cue, const Rgb& own, double load);

// An exercise's `cues` block on top of `cues`: the tension warning fraction (tension_warning)
// and the forces where the jaws turn orange (instrument_force_warning [N]) and the dome and
// eyelets pink (dome_force_warning [N]). Onsets, colours and switches stay as they are.
ColorCues withExerciseWarnings(ColorCues cues, double tensionWarning, double instrumentForceWarning,
                               double domeForceWarning);

struct ColorCuesLoad {
  std::optional<ColorCues> cues;
  std::string error;  ///< "file:line:column: message" when cues is empty
};

// Reads a colour-cue file; fields not in the file keep their defaults.
ColorCuesLoad loadColorCues(const std::string& path);

}  // namespace app
