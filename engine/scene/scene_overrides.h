#pragma once
// --set overrides: "dotted.path=value" replaces the node at that path of a parsed scene file.
// Internal to the scene library.

#include <string>
#include <vector>

#include "engine/scene/yaml_reader.h"

namespace engine {

// Splits "a.b.0.c=value" into its path and value; false (with *why) when it is not of that form.
bool splitOverride(const std::string& text, std::vector<std::string>& path, std::string& value,
                   std::string* why);

// Applies the overrides to the tree in order. A malformed override or a path the file does not
// have becomes a ConfigError in `errors` (file "--set"); each replaced node is registered with
// the reader so that problems in it are reported at the key it replaced.
void applyOverrides(YAML::Node root, const std::vector<std::string>& overrides, YamlReader& reader,
                    std::vector<ConfigError>& errors);

}  // namespace engine
