#include "app/input/gamepad.h"

#include <gtest/gtest.h>

namespace app {
namespace {

const ViewBasis kView{engine::Vec3::UnitX(), engine::Vec3::UnitZ(), engine::Vec3::UnitY(), 1e-4};

TEST(gamepad, SticksMoveTheirHandsTriggersCloseTheJaws) {
  GamepadState pad;
  pad.axes = {1.0f, 0.0f, 0.0f, -1.0f, 1.0f, -1.0f};  // left stick right, right stick up, LT pressed
  TargetPair t;
  const MotionSettings s;
  EXPECT_FALSE(applyGamepad(pad, 0.5, kView, s, t));
  EXPECT_NEAR((t[0].position - engine::Vec3(0.5 * s.gamepadSpeed, 0, 0)).norm(), 0, 1e-8);
  EXPECT_NEAR((t[1].position - engine::Vec3(0, 0, 0.5 * s.gamepadSpeed)).norm(), 0, 1e-8);
  EXPECT_DOUBLE_EQ(t[0].jaw, 0.0);
  EXPECT_DOUBLE_EQ(t[1].jaw, kJawOpen);
}

TEST(gamepad, BumperTurnsTheStickIntoDepthDeadZoneAndClutch) {
  GamepadState pad;
  pad.axes = {0.1f, 0.1f, 0.0f, -1.0f, -1.0f, -1.0f};  // left stick within the dead zone
  pad.buttons[kPadRB] = 1;
  TargetPair t;
  const MotionSettings s;
  applyGamepad(pad, 1.0, kView, s, t);
  EXPECT_EQ(t[0].position, engine::Vec3::Zero());
  EXPECT_NEAR((t[1].position - engine::Vec3(0, s.gamepadSpeed, 0)).norm(), 0, 1e-8);
  pad.buttons[kPadA] = 1;  // clutch
  const TargetPair before = t;
  EXPECT_TRUE(applyGamepad(pad, 1.0, kView, s, t));
  EXPECT_EQ(t[1].position, before[1].position);
  EXPECT_DOUBLE_EQ(deadZone(0.15f), 0.0);
  EXPECT_NEAR(deadZone(1.0f), 1.0, 1e-6);
  EXPECT_NEAR(deadZone(-1.0f), -1.0, 1e-6);
}

TEST(gamepad, DpadAndFaceButtonsRollTheWrists) {
  GamepadState pad;
  pad.buttons[kPadRight] = 1;
  pad.buttons[kPadX] = 1;
  TargetPair t;
  const MotionSettings s;
  applyGamepad(pad, 0.2, kView, s, t);
  EXPECT_NEAR(Eigen::AngleAxisd(t[0].orientation).angle(), 0.2 * s.rotationSpeed, 1e-8);
  EXPECT_NEAR(Eigen::AngleAxisd(t[1].orientation).angle(), 0.2 * s.rotationSpeed, 1e-8);
  EXPECT_GT(Eigen::AngleAxisd(t[0].orientation).axis().x() * Eigen::AngleAxisd(t[1].orientation).axis().x(), -1.1);
}

}  // namespace
}  // namespace app
