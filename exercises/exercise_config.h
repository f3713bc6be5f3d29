#pragma once
// Telling exercise configs from scenes, and finding shipped exercises by name.

#include <string>
#include <vector>

#include "engine/scene/config_error.h"

namespace exercises {

// Names of the exercises this build knows (the values of a config's `exercise` key).
inline const std::vector<std::string>& exerciseNames() {
  static const std::vector<std::string> names = {"frs-dome-knot"};
  return names;
}

// What a YAML file holds, from its top-level keys: `exercise` makes it an exercise config,
// `keyframes` a scripted trajectory, anything else (or a file that cannot be read or parsed,
// which the scene loader then reports) a scene.
enum class ConfigKind { Scene, Exercise, Trajectory };
ConfigKind configKindOf(const std::string& path);
inline bool isExerciseConfig(const std::string& path) { return configKindOf(path) == ConfigKind::Exercise; }

// The config of a shipped exercise: NAME -> exercises/NAME.yaml under $SUTURESIM_ASSETS, or
// under assets/ in the working directory or one of its parents. Empty when there is none.
std::string findShippedExercise(const std::string& name);

// Checks an exercise config and everything it names. On success `summary` says what it sets
// up in one line; otherwise `errors` has every problem.
struct ExerciseCheck {
  std::string summary;
  std::vector<engine::ConfigError> errors;
  bool ok() const { return errors.empty(); }
};
ExerciseCheck checkExercise(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace exercises
