#include "app/validate_command.h"

#include "engine/scene/scene.h"

namespace app {

int validateCommand(const CliOptions& options, std::ostream& out, std::ostream& err) {
  const engine::SceneLoad load = engine::loadScene(options.scene, options.overrides);
  if (!load.scene) {
    for (const engine::ConfigError& e : load.errors) err << e.str() << "\n";
    return kExitBadInput;
  }
  int segments = 0;
  for (const engine::ThreadDef& t : load.scene->threads) segments += t.segments;
  out << options.scene << ": ok (" << segments << " segments, duration " << load.scene->duration << " s)\n";
  return kExitOk;
}

}  // namespace app
