#pragma once
// suturesim run SCENE with a display: the trainer's window (GLFW, OpenGL 3.3 core, Dear ImGui).

#include <ostream>
#include <string>

#include "app/cli.h"
#include "app/render/color_cues.h"
#include "engine/scene/scene.h"

namespace app {

struct WindowResult {
  bool opened = false;  ///< false: no window could be made (`error` says why); nothing ran
  int status = kExitOk;
  std::string error;
};

// Runs the interactive session until the window closes (or --frames); writes --report,
// --screenshot and --video as asked.
WindowResult runWindowSession(const engine::Scene& scene, const CliOptions& options, const ColorCues& cues,
                              std::ostream& out, std::ostream& err);

}  // namespace app
