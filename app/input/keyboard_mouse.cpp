#include "app/input/keyboard_mouse.h"

#include <algorithm>

#include "engine/math/so3.h"

namespace app {
namespace {

int index(Key k) { return static_cast<int>(k); }

}  // namespace

bool KeyboardMouseMapper::handle(const InputEvent& e, const ViewBasis& view, const MotionSettings& settings,
                                 TargetPair& targets) {
  InstrumentTarget& t = target(targets, selected_);
  switch (e.type) {
    case InputEvent::Type::KeyDown:
      held_[index(e.key)] = true;
      switch (e.key) {
        case Key::Digit1: selected_ = Hand::Left; return true;
        case Key::Digit2: selected_ = Hand::Right; return true;
        case Key::Tab: selected_ = selected_ == Hand::Left ? Hand::Right : Hand::Left; return true;
        case Key::Space: {
          bool& closed = jawClosed_[static_cast<int>(selected_)];
          closed = !closed;
          return true;
        }
        case Key::C: clutch_ = true; return true;
        case Key::Other: return false;
        default: return true;
      }
    case InputEvent::Type::KeyUp:
      held_[index(e.key)] = false;
      if (e.key == Key::C) clutch_ = false;
      return e.key != Key::Other;
    case InputEvent::Type::ButtonDown:
      if (e.button != MouseButton::Right) return false;
      dragging_ = true;
      return true;
    case InputEvent::Type::ButtonUp:
      if (e.button != MouseButton::Right) return false;
      dragging_ = false;
      return true;
    case InputEvent::Type::MouseMove: {
      const double dx = e.x - cursorX_, dy = e.y - cursorY_;
      const bool had = haveCursor_;
      cursorX_ = e.x;
      cursorY_ = e.y;
      haveCursor_ = true;
      if (!dragging_) return false;
      if (had && !clutch_) t.position += view.metresPerPixel * (dx * view.right - dy * view.up);
      return true;
    }
    case InputEvent::Type::Scroll:
      if (e.shift) return false;
      if (!clutch_) t.position += settings.wheelStep * e.y * view.forward;
      return true;
  }
  return false;
}

void KeyboardMouseMapper::update(double dt, const MotionSettings& settings, TargetPair& targets) {
  InstrumentTarget& t = target(targets, selected_);
  for (int hand = 0; hand < 2; ++hand) {
    InstrumentTarget& h = targets[hand];
    const double goal = jawClosed_[hand] ? 0.0 : kJawOpen;
    const double step = settings.jawSpeed * dt;
    h.jaw = h.jaw < goal ? std::min(goal, h.jaw + step) : std::max(goal, h.jaw - step);
  }
  if (clutch_) return;
  // Wrist rotation about the instrument's own axes (x: roll, y: pitch, z: yaw).
  const double a = settings.rotationSpeed * dt;
  engine::Vec3 w = engine::Vec3::Zero();
  w.x() = a * ((held_[index(Key::E)] ? 1 : 0) - (held_[index(Key::Q)] ? 1 : 0));
  w.y() = a * ((held_[index(Key::W)] ? 1 : 0) - (held_[index(Key::S)] ? 1 : 0));
  w.z() = a * ((held_[index(Key::A)] ? 1 : 0) - (held_[index(Key::D)] ? 1 : 0));
  if (w.squaredNorm() > 0) t.orientation = (t.orientation * engine::expQuat(w)).normalized();
}

}  // namespace app
