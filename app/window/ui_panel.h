#pragma once
// The trainer's Dear ImGui panel: session controls, colour cues (tension, instrument and
// obstacle force, needle load), the material, solver statistics, the live tension gauge, the
// instruments' contact forces and, in an exercise, its goals so far: phase, knot, faults, score. Draws with ImGui; returns what the user asked for.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/input/keyboard_mouse.h"
#include "app/input/udp_pose.h"
#include "app/render/color_cues.h"
#include "app/render/renderer.h"
#include "app/render/snapshot.h"
#include "app/window/simulation_loop.h"
#include "exercises/frs_dome_knot/exercise.h"

namespace app {

struct PanelState {
  // Shown.
  std::string sceneName;
  double frameMs = 0;  ///< render loop [ms a frame]
  LoopStats loop;
  bool paused = false;
  bool failed = false;
  Hand selected = Hand::Left;
  std::array<bool, 2> holding{false, false};
  bool rightOnScissors = false;  ///< the right hand drives the scissors (key 3), not its needle driver
  bool clutch = false;
  std::string gamepad;  ///< name of the connected gamepad, empty if none
  int udpPort = 0;      ///< 0: no pose stream
  UdpStats udp;
  bool recording = false;
  std::vector<float> tensionHistory;  ///< max tension over the last seconds [N]
  std::optional<exercises::ExerciseOutcome> exercise;  ///< with the snapshot; nothing for a scene
  // Edited.
  double speed = 1.0;
  MotionSettings* motion = nullptr;
  ColorCues* cues = nullptr;
  RenderOptions* render = nullptr;
};

struct PanelActions {
  bool togglePause = false;
  bool step = false;
  bool reset = false;
  bool screenshot = false;
};

PanelActions drawPanel(const WorldSnapshot& snapshot, PanelState& state);

}  // namespace app
