#pragma once
// suturesim run SCENE with a display: the trainer's window (GLFW, OpenGL 3.3 core, Dear ImGui).

#include <optional>
#include <ostream>
#include <string>

#include "app/cli.h"
#include "app/render/color_cues.h"
#include "app/window/simulation_loop.h"
#include "engine/scene/scene.h"

namespace app {

struct WindowResult {
  bool opened = false;  ///< false: no window could be made (`error` says why); nothing ran
  int status = kExitOk;
  std::string error;
};

// What the window runs: a scene or an exercise, as a session the physics thread rebuilds on reset.
struct WindowSource {
  std::string name;        ///< in the title and the panel
  double timeStep = 1e-3;  ///< [s]
  double duration = 0;     ///< the report's nominal duration [s]
  std::string configFile;  ///< its text goes into a --record recording
  SimulationLoop::SessionFactory makeSession;
  std::optional<Bounds> focus;  ///< what the camera frames first; default the whole scene
};

// Runs the interactive session until the window closes (or --frames); writes --report,
// --screenshot and --video as asked.
WindowResult runWindowSession(const WindowSource& source, const CliOptions& options, const ColorCues& cues,
                              std::ostream& out, std::ostream& err);
// A scene's session (the scene must outlive the call).
WindowResult runWindowSession(const engine::Scene& scene, const CliOptions& options, const ColorCues& cues,
                              std::ostream& out, std::ostream& err);

}  // namespace app
