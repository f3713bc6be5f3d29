#include "app/input/gamepad.h"

#include <algorithm>
#include <cmath>

#include "engine/math/so3.h"

namespace app {

double deadZone(float axis) {
  const double a = std::clamp(static_cast<double>(axis), -1.0, 1.0);
  if (std::abs(a) <= kStickDeadZone) return 0;
  return (a - std::copysign(kStickDeadZone, a)) / (1 - kStickDeadZone);
}

bool applyGamepad(const GamepadState& pad, double dt, const ViewBasis& view, const MotionSettings& settings,
                  TargetPair& targets) {
  const bool clutch = pad.buttons[kPadA] != 0;
  for (int hand = 0; hand < 2; ++hand) {
    InstrumentTarget& t = targets[hand];
    const double trigger = std::clamp((static_cast<double>(pad.axes[4 + hand]) + 1) / 2, 0.0, 1.0);
    if (clutch) continue;
    t.jaw = kJawOpen * (1 - trigger);
    const double x = deadZone(pad.axes[2 * hand]), y = -deadZone(pad.axes[2 * hand + 1]);
    const bool depth = pad.buttons[hand == 0 ? kPadLB : kPadRB] != 0;
    const double v = settings.gamepadSpeed * dt;
    t.position += v * x * view.right + v * y * (depth ? view.forward : view.up);
    const int rollPlus = hand == 0 ? kPadRight : kPadB, rollMinus = hand == 0 ? kPadLeft : kPadX;
    const double roll = settings.rotationSpeed * dt * ((pad.buttons[rollPlus] ? 1 : 0) - (pad.buttons[rollMinus] ? 1 : 0));
    if (roll != 0) t.orientation = (t.orientation * engine::expQuat(engine::Vec3(roll, 0, 0))).normalized();
  }
  return clutch;
}

}  // namespace app
