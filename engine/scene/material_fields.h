#pragma once
// The YAML fields of a Material, shared by the presets file and a scene's material_overrides.
// Internal to the scene library.

#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/yaml_reader.h"
#include "engine/thread/material.h"

namespace engine {

// diameter, collision_diameter, young_modulus, poisson_ratio, density, rupture_force.
KeyList materialFieldKeys();

// Reads the fields present in `map` into `material`, checking that each is physical; `what`
// names the map in messages. Returns the keys that were read.
std::vector<std::string> readMaterialFields(YamlReader& reader, const YAML::Node& map, std::string_view what,
                                            Material& material);
// Copies the field named by a key of materialFieldKeys().
void copyMaterialField(const std::string& key, const Material& from, Material& to);

}  // namespace engine
