#pragma once
// Circular suture needles (presets in assets/needles.yaml).

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/config_error.h"

namespace exercises {

struct NeedleDef {
  std::string name;
  engine::Real length = 0.022;         ///< along the curve, point to swage [m]
  engine::Real circleFraction = 0.5;   ///< part of a full circle the needle spans (1/2, 3/8) [-]
  engine::Real wireDiameter = 0.4e-3;  ///< [m]

  engine::Real arcAngle() const { return 2 * engine::kPi * circleFraction; }  ///< [rad]
  engine::Real radius() const { return length / arcAngle(); }                  ///< of the curve [m]
  engine::Real chord() const { return 2 * radius() * std::sin(0.5 * arcAngle()); }  ///< point to swage [m]
};

struct NeedleLibrary {
  std::string path;
  std::map<std::string, NeedleDef> presets;

  const NeedleDef* find(const std::string& name) const;
  std::string namesText() const;  ///< "a, b or c"
};

// library is set exactly when errors is empty.
struct NeedlesLoad {
  std::optional<NeedleLibrary> library;
  std::vector<engine::ConfigError> errors;
};

// Reads a presets file (every preset gives length, circle_fraction and wire_diameter). Never throws.
NeedlesLoad loadNeedles(const std::string& path);

// The presets file for a config: $SUTURESIM_ASSETS/needles.yaml when that variable is set, else
// the first needles.yaml or assets/needles.yaml in the config's directory or one of its parents.
// Empty when there is none.
std::string findNeedlesFile(const std::string& configPath);

}  // namespace exercises
