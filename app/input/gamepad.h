#pragma once
// A gamepad (GLFW's standard mapping) to the two instrument targets, as a pure function:
//   left / right stick        move the left / right target in the view plane (velocity)
//   LB / RB held              that stick's vertical axis moves in depth instead
//   left / right trigger      close that hand's jaw (analog)
//   D-pad left/right, X / B   wrist roll of the left / right target
//   A held                    clutch

#include <array>

#include "app/input/keyboard_mouse.h"
#include "app/input/targets.h"

namespace app {

// GLFWgamepadstate's layout: axes LX, LY, RX, RY, LT, RT (sticks in [-1, 1], y down; triggers
// -1 released to 1 pressed); buttons A, B, X, Y, LB, RB, Back, Start, Guide, LThumb, RThumb,
// DUp, DRight, DDown, DLeft.
struct GamepadState {
  std::array<float, 6> axes{0, 0, 0, 0, -1, -1};
  std::array<unsigned char, 15> buttons{};
};

enum GamepadButton { kPadA = 0, kPadB, kPadX, kPadY, kPadLB, kPadRB, kPadBack, kPadStart, kPadGuide,
                     kPadLThumb, kPadRThumb, kPadUp, kPadRight, kPadDown, kPadLeft };

inline constexpr float kStickDeadZone = 0.15f;

// Moves the targets for dt seconds of the pad held in `pad`. Returns whether the clutch is held.
bool applyGamepad(const GamepadState& pad, double dt, const ViewBasis& view, const MotionSettings& settings,
                  TargetPair& targets);

// A stick axis with the dead zone removed and rescaled to [-1, 1].
double deadZone(float axis);

}  // namespace app
