#include "engine/scene/material_fields.h"

#include <array>
#include <cassert>
#include <string>

namespace engine {
namespace {

constexpr std::array<std::string_view, 6> kKeys = {
    "diameter", "collision_diameter", "young_modulus", "poisson_ratio", "density", "rupture_force"};

// The member a key of kKeys names (M is Material or const Material).
template <class M>
auto& field(const std::string& key, M& m) {
  if (key == "diameter") return m.diameter;
  if (key == "collision_diameter") return m.collisionDiameter;
  if (key == "young_modulus") return m.youngModulus;
  if (key == "poisson_ratio") return m.poissonRatio;
  if (key == "density") return m.density;
  assert(key == "rupture_force");
  return m.ruptureForce;
}

}  // namespace

KeyList materialFieldKeys() { return kKeys; }

std::vector<std::string> readMaterialFields(YamlReader& reader, const YAML::Node& map, std::string_view what,
                                            Material& material) {
  // Stable isotropic solids have -1 < nu < 0.5.
  const auto stablePoisson = [](Real nu) { return nu > -1 && nu < 0.5; };
  std::vector<std::string> read;
  reader.forEachEntry(map, what, kKeys, [&](const std::string& key, const YAML::Node& value) {
    const std::string name = std::string(what) + "." + key;
    const bool ok =
        key == "poisson_ratio"
            ? reader.readReal(value, name, material.poissonRatio, stablePoisson, "be in (-1, 0.5)")
            : reader.readReal(value, name, field(key, material), isPositive, "be positive");
    if (ok) read.push_back(key);
  });
  return read;
}

void copyMaterialField(const std::string& key, const Material& from, Material& to) {
  field(key, to) = field(key, from);
}

}  // namespace engine
