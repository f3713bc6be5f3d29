#include "exercises/needle.h"

#include "engine/scene/yaml_reader.h"
#include "exercises/asset_files.h"

namespace exercises {
namespace {

constexpr std::string_view kNeedleKeys[] = {"length", "circle_fraction", "wire_diameter"};

bool isFraction(engine::Real v) { return v > 0 && v < 1; }

}  // namespace

const NeedleDef* NeedleLibrary::find(const std::string& name) const {
  const auto it = presets.find(name);
  return it == presets.end() ? nullptr : &it->second;
}

std::string NeedleLibrary::namesText() const {
  std::vector<std::string_view> names;
  for (const auto& [name, n] : presets) names.push_back(name);
  return engine::joinChoices(names);
}

NeedlesLoad loadNeedles(const std::string& path) {
  NeedlesLoad load;
  YAML::Node root;
  if (!engine::loadYamlFile(path, "needle presets file", root, load.errors)) return load;
  engine::YamlReader reader(path, load.errors);
  NeedleLibrary lib;
  lib.path = path;
  if (!root.IsMap()) {
    reader.error(root, "the needle presets file must be a map of preset names, got " + engine::describeNode(root));
    return load;
  }
  for (auto it = root.begin(); it != root.end(); ++it) {
    std::string name;
    if (!reader.readString(it->first, "a needle preset name", name)) continue;
    if (lib.presets.count(name) != 0) {
      reader.error(it->first, "duplicate needle preset '" + name + "'");
      continue;
    }
    NeedleDef n;
    n.name = name;
    const std::string what = "needle '" + name + "'";
    reader.forEachEntry(it->second, what, kNeedleKeys, [&](const std::string& key, const YAML::Node& v) {
      if (key == "length") reader.readReal(v, what + ".length", n.length, engine::isPositive, "be positive");
      if (key == "circle_fraction")
        reader.readReal(v, what + ".circle_fraction", n.circleFraction, isFraction, "be between 0 and 1");
      if (key == "wire_diameter")
        reader.readReal(v, what + ".wire_diameter", n.wireDiameter, engine::isPositive, "be positive");
    });
    reader.requireKeys(it->second, what, kNeedleKeys);
    lib.presets.emplace(name, n);
  }
  if (load.errors.empty()) load.library = std::move(lib);
  return load;
}

std::string findNeedlesFile(const std::string& configPath) { return findAssetFile(configPath, "needles.yaml"); }

}  // namespace exercises
