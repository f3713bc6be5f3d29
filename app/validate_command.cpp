#include "app/validate_command.h"

#include <filesystem>

#include "engine/scene/scene.h"
#include "exercises/exercise_config.h"
#include "exercises/trajectory.h"

namespace app {

std::string resolveConfigPath(const std::string& argument) {
  std::error_code ec;
  if (std::filesystem::exists(argument, ec)) return argument;
  const std::string shipped = exercises::findShippedExercise(argument);
  return shipped.empty() ? argument : shipped;
}

int validateCommand(const CliOptions& options, std::ostream& out, std::ostream& err) {
  const std::string path = resolveConfigPath(options.scene);
  const exercises::ConfigKind kind = exercises::configKindOf(path);
  if (kind == exercises::ConfigKind::Trajectory) {
    const exercises::TrajectoryLoad load = exercises::loadTrajectory(path);
    if (!load.trajectory) {
      for (const engine::ConfigError& e : load.errors) err << e.str() << "\n";
      return kExitBadInput;
    }
    out << path << ": ok (trajectory:";
    for (int i = 0; i < exercises::kInstrumentCount; ++i) {
      const auto instrument = static_cast<exercises::Instrument>(i);
      if (load.trajectory->has(instrument))
        out << " " << exercises::instrumentName(instrument) << " " << load.trajectory->keyframes(instrument).size()
            << " keyframes,";
    }
    out << " ends at " << load.trajectory->endTime() << " s)\n";
    return kExitOk;
  }
  if (kind == exercises::ConfigKind::Exercise) {
    const exercises::ExerciseCheck check = exercises::checkExercise(path, options.overrides);
    if (!check.ok()) {
      for (const engine::ConfigError& e : check.errors) err << e.str() << "\n";
      return kExitBadInput;
    }
    out << path << ": ok (" << check.summary << ")\n";
    return kExitOk;
  }
  const engine::SceneLoad load = engine::loadScene(path, options.overrides);
  if (!load.scene) {
    for (const engine::ConfigError& e : load.errors) err << e.str() << "\n";
    return kExitBadInput;
  }
  int segments = 0;
  for (const engine::ThreadDef& t : load.scene->threads) segments += t.segments;
  out << path << ": ok (" << segments << " segments, duration " << load.scene->duration << " s)\n";
  return kExitOk;
}

}  // namespace app
