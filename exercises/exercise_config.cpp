#include "exercises/exercise_config.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "exercises/asset_files.h"
#include "exercises/frs_dome_knot/config.h"

namespace exercises {

ConfigKind configKindOf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return ConfigKind::Scene;
  try {
    std::ifstream in(path, std::ios::binary);
    const YAML::Node root = YAML::Load(in);
    if (!root.IsMap()) return ConfigKind::Scene;
    for (auto it = root.begin(); it != root.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      if (it->first.Scalar() == "exercise") return ConfigKind::Exercise;
      if (it->first.Scalar() == "keyframes") return ConfigKind::Trajectory;
    }
  } catch (const std::exception&) {
    return ConfigKind::Scene;
  }
  return ConfigKind::Scene;
}

std::string findShippedExercise(const std::string& name) {
  for (const std::string& known : exerciseNames())
    if (name == known) {
      const std::string file = findAssetFile("./here", "exercises/" + name + ".yaml");
      std::error_code ec;
      return !file.empty() && std::filesystem::is_regular_file(file, ec) ? file : std::string();
    }
  return {};
}

ExerciseCheck checkExercise(const std::string& path, const std::vector<std::string>& overrides) {
  // One kind so far; its loader also rejects an unknown `exercise` value at its line:column.
  FrsDomeKnotLoad load = loadFrsDomeKnotConfig(path, overrides);
  ExerciseCheck check;
  check.errors = std::move(load.errors);
  if (!load.config) return check;
  const FrsDomeKnotConfig& c = *load.config;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s thread %g m in %d segments, %s needle, eyelets %s and %s, time limit %g s, step %g s",
                kFrsDomeKnotName, c.material.name.c_str(), c.threadLength, c.segments, c.needle.name.c_str(),
                c.eyelets[0].c_str(), c.eyelets[1].c_str(), c.timeLimit, c.timeStep);
  check.summary = buf;
  if (c.script) check.summary += ", script " + c.scriptPath;
  return check;
}

}  // namespace exercises
