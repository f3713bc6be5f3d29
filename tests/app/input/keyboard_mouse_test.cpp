#include "app/input/keyboard_mouse.h"

#include <gtest/gtest.h>

namespace app {
namespace {

InputEvent key(Key k, bool down = true) {
  InputEvent e;
  e.type = down ? InputEvent::Type::KeyDown : InputEvent::Type::KeyUp;
  e.key = k;
  return e;
}
InputEvent move(double x, double y) {
  InputEvent e;
  e.type = InputEvent::Type::MouseMove;
  e.x = x;
  e.y = y;
  return e;
}
InputEvent button(MouseButton b, bool down) {
  InputEvent e;
  e.type = down ? InputEvent::Type::ButtonDown : InputEvent::Type::ButtonUp;
  e.button = b;
  return e;
}
InputEvent scroll(double notches, bool shift = false) {
  InputEvent e;
  e.type = InputEvent::Type::Scroll;
  e.y = notches;
  e.shift = shift;
  return e;
}

class keyboard_mouse : public testing::Test {
 protected:
  bool feed(const InputEvent& e) { return mapper.handle(e, view, settings, targets); }
  KeyboardMouseMapper mapper;
  ViewBasis view{engine::Vec3::UnitX(), engine::Vec3::UnitZ(), engine::Vec3::UnitY(), 1e-4};
  MotionSettings settings;
  TargetPair targets;
};

TEST_F(keyboard_mouse, RightDragMovesTheSelectedTargetInTheViewPlane) {
  feed(move(100, 100));
  EXPECT_TRUE(feed(button(MouseButton::Right, true)));
  EXPECT_TRUE(feed(move(150, 80)));  // 50 px right, 20 px up
  EXPECT_TRUE(feed(button(MouseButton::Right, false)));
  EXPECT_NEAR((targets[0].position - engine::Vec3(5e-3, 0, 2e-3)).norm(), 0, 1e-12);
  EXPECT_EQ(targets[1].position, engine::Vec3::Zero());
  EXPECT_FALSE(feed(move(200, 200)));  // no drag: for the camera
  EXPECT_FALSE(feed(button(MouseButton::Left, true)));
}

TEST_F(keyboard_mouse, SelectionWheelDepthAndClutch) {
  feed(key(Key::Digit2));
  EXPECT_EQ(mapper.selected(), Hand::Right);
  EXPECT_TRUE(feed(scroll(3)));
  EXPECT_NEAR(targets[1].position.y(), 3 * settings.wheelStep, 1e-15);
  EXPECT_FALSE(feed(scroll(1, true)));  // Shift + wheel zooms the camera
  feed(key(Key::C));
  EXPECT_TRUE(mapper.clutch());
  feed(scroll(5));
  EXPECT_NEAR(targets[1].position.y(), 3 * settings.wheelStep, 1e-15);
  feed(key(Key::C, false));
  feed(key(Key::Tab));
  EXPECT_EQ(mapper.selected(), Hand::Left);
}

TEST_F(keyboard_mouse, SpaceClosesTheJawAndHeldKeysTurnTheWrist) {
  feed(key(Key::Space));
  mapper.update(1.0, settings, targets);
  EXPECT_DOUBLE_EQ(targets[0].jaw, 0.0);
  EXPECT_TRUE(targets[0].grasping());
  EXPECT_DOUBLE_EQ(targets[1].jaw, kJawOpen);
  feed(key(Key::E));
  mapper.update(0.1, settings, targets);
  feed(key(Key::E, false));
  mapper.update(0.1, settings, targets);
  const Eigen::AngleAxisd aa(targets[0].orientation);
  EXPECT_NEAR(aa.angle(), 0.1 * settings.rotationSpeed, 1e-12);
  EXPECT_NEAR(std::abs(aa.axis().x()), 1.0, 1e-12);  // roll about the instrument axis
}

}  // namespace
}  // namespace app
