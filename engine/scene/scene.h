#pragma once
// A scene: a world and its threads, read from a YAML file (assets/scenes/*.yaml) with optional
// command-line overrides.

#include <optional>
#include <string>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/math/types.h"
#include "engine/scene/config_error.h"
#include "engine/solver/settings.h"
#include "engine/thread/thread.h"

namespace engine {

struct Scene {
  std::string name;  ///< the file's `name`, else the file name without extension
  WorldDef world;
  std::vector<ThreadDef> threads;  ///< each passes validateThreadDef
  std::vector<Shape> shapes;       ///< the obstacles, in file order (meshes loaded)
  Real duration = 0;               ///< how long a run lasts [s]
  std::string path;                ///< the scene file as given
};

// scene is set exactly when errors is empty.
struct SceneLoad {
  std::optional<Scene> scene;
  std::vector<ConfigError> errors;  ///< every problem found, in file order
};

// Reads a scene file. overrides are "dotted.path=value" strings (--set): the path names a node
// of the file, list items by index (loads.0.force, obstacles.1.friction). A key the file lacks may
// be added if the schema knows it; a map missing on the way is created (contact.tolerance=1e-5 in
// a file without contact:), a list item is not. The value is any YAML and replaces that node.
// Never throws: a missing file, a syntax error, an unknown key, a wrong type or a non-physical
// value each become a ConfigError at the offending node's line:column.
SceneLoad loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// Whether an override has the form "key.key.0.key=value" (non-empty keys of letters, digits,
// '_' or '-'); if not, *why says what is wrong.
bool isOverrideSyntaxValid(const std::string& override, std::string* why = nullptr);

}  // namespace engine
