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

// True when the file is a YAML map with a top-level `exercise` key (an exercise config rather
// than a scene). A file that cannot be read or parsed is not one (the scene loader reports it).
bool isExerciseConfig(const std::string& path);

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
