#pragma once
// Material presets: a YAML file (assets/materials.yaml) that maps preset names to the fields of
// a Material.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/config_error.h"
#include "engine/thread/material.h"

namespace engine {

struct MaterialLibrary {
  std::string path;                         ///< the file the presets were read from
  std::map<std::string, Material> presets;  ///< by name

  // The preset of that name, or nullptr.
  const Material* find(const std::string& name) const;
  // "a, b or c", for messages.
  std::string namesText() const;
};

// library is set exactly when errors is empty.
struct MaterialsLoad {
  std::optional<MaterialLibrary> library;
  std::vector<ConfigError> errors;
};

// Reads a presets file. Every preset gives all six fields: diameter, collision_diameter,
// young_modulus, poisson_ratio, density, rupture_force. Never throws.
MaterialsLoad loadMaterials(const std::string& path);

// The presets file for a scene: $SUTURESIM_ASSETS/materials.yaml when that variable is set,
// else the first materials.yaml or assets/materials.yaml in the scene's directory or one of its
// parents. Empty when there is none.
std::string findMaterialsFile(const std::string& scenePath);

}  // namespace engine
