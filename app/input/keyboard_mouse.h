#pragma once
// Mouse and keyboard to instrument targets, as pure logic on synthetic events (the window turns
// GLFW callbacks into these events).
//   1 / 2 or Tab     select the left / right instrument (Tab toggles)
//   right drag       move the selected target in the view plane (follows the cursor)
//   wheel            move it in depth (away from / towards the camera)
//   Q / E            wrist roll, W / S pitch, A / D yaw (held)
//   Space            close / open the jaw (a closed jaw grasps)
//   C (held)         clutch: the instruments do not follow any device
// The camera keeps the left and middle buttons and Shift + wheel.

#include "app/input/targets.h"

namespace app {

enum class Key { Other, Tab, Digit1, Digit2, Q, E, W, S, A, D, Space, C };
enum class MouseButton { Left, Right, Middle };

struct InputEvent {
  enum class Type { KeyDown, KeyUp, MouseMove, ButtonDown, ButtonUp, Scroll };
  Type type = Type::MouseMove;
  Key key = Key::Other;
  MouseButton button = MouseButton::Left;
  double x = 0, y = 0;  ///< MouseMove: cursor [px]; Scroll: offsets [notches]
  bool shift = false;
};

// The camera's axes at the target, and the world size of one pixel there.
struct ViewBasis {
  engine::Vec3 right = engine::Vec3::UnitX();
  engine::Vec3 up = engine::Vec3::UnitZ();
  engine::Vec3 forward = engine::Vec3::UnitY();
  double metresPerPixel = 1e-4;
};

struct MotionSettings {
  double consoleScale = 0.5;    ///< pose devices: instrument motion per master motion
  double wheelStep = 2e-3;      ///< depth per wheel notch [m]
  double rotationSpeed = 1.5;   ///< keyboard and gamepad wrist rotation [rad/s]
  double gamepadSpeed = 0.05;   ///< a full stick deflection [m/s]
  double jawSpeed = 4.0;        ///< jaw opening or closing [rad/s]
};

class KeyboardMouseMapper {
 public:
  // Returns true when the event drove an instrument (the camera should ignore it).
  bool handle(const InputEvent& event, const ViewBasis& view, const MotionSettings& settings, TargetPair& targets);
  // Held keys over dt seconds: wrist rotation and the jaw moving towards open or closed.
  void update(double dt, const MotionSettings& settings, TargetPair& targets);

  Hand selected() const { return selected_; }
  bool clutch() const { return clutch_; }
  bool dragging() const { return dragging_; }

 private:
  Hand selected_ = Hand::Left;
  bool clutch_ = false;
  bool dragging_ = false;
  bool haveCursor_ = false;
  double cursorX_ = 0, cursorY_ = 0;
  bool jawClosed_[2] = {false, false};
  bool held_[12] = {};
};

}  // namespace app
