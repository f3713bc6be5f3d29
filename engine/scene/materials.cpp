#include "engine/scene/materials.h"

#include <cstdlib>
#include <filesystem>

#include "engine/scene/material_fields.h"
#include "engine/scene/yaml_reader.h"

namespace engine {

const Material* MaterialLibrary::find(const std::string& name) const {
  const auto it = presets.find(name);
  return it == presets.end() ? nullptr : &it->second;
}

std::string MaterialLibrary::namesText() const {
  std::vector<std::string_view> names;
  for (const auto& [name, material] : presets) names.push_back(name);
  return joinChoices(names);
}

MaterialsLoad loadMaterials(const std::string& path) {
  MaterialsLoad result;
  try {
    YAML::Node root;
    if (!loadYamlFile(path, "materials file", root, result.errors)) return result;
    YamlReader reader(path, result.errors);
    MaterialLibrary library;
    library.path = path;
    if (!root.IsMap() || root.size() == 0) {
      reader.error(root,
                   "a materials file must map preset names to material fields, got " + describeNode(root));
      return result;
    }
    for (auto it = root.begin(); it != root.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node fields = it->second;
      if (!key.IsScalar()) {
        reader.error(key, "a preset name must be a plain name, got " + describeNode(key));
        continue;
      }
      const std::string name = key.Scalar();
      if (library.presets.count(name) != 0) {
        reader.error(key, "duplicate preset '" + name + "'");
        continue;
      }
      if (!fields.IsMap()) {
        reader.error(fields, "preset " + singleQuoted(name) + " must be a map of " +
                                 joinChoices(materialFieldKeys()) + ", got " + describeNode(fields));
        continue;
      }
      Material m;
      m.name = name;
      const int before = reader.errorCount();
      readMaterialFields(reader, fields, name, m);
      reader.requireKeys(fields, "preset " + singleQuoted(name), materialFieldKeys());
      if (reader.errorCount() == before) library.presets.emplace(name, m);
    }
    if (result.errors.empty()) result.library = std::move(library);
  } catch (const std::exception& e) {
    result.errors.push_back(
        ConfigError{path, 0, 0, std::string("internal error while reading: ") + e.what()});
    result.library.reset();
  }
  return result;
}

std::string findMaterialsFile(const std::string& scenePath) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* assets = std::getenv("SUTURESIM_ASSETS"); assets != nullptr && *assets != '\0')
    return (fs::path(assets) / "materials.yaml").string();
  fs::path dir = fs::absolute(fs::path(scenePath), ec).parent_path();
  if (ec) return {};
  while (true) {
    for (const fs::path& candidate : {dir / "materials.yaml", dir / "assets" / "materials.yaml"})
      if (fs::is_regular_file(candidate, ec)) {
        // Keep paths relative when the scene's is, so messages stay short.
        if (fs::path(scenePath).is_relative()) {
          const fs::path relative = fs::relative(candidate, ec);
          if (!ec && !relative.empty()) return relative.string();
        }
        return candidate.lexically_normal().string();
      }
    if (!dir.has_parent_path() || dir.parent_path() == dir) return {};
    dir = dir.parent_path();
  }
}

}  // namespace engine
