// Each shape role's colour and its cue, in exact numbers.

#include <gtest/gtest.h>

#include "app/render/shape_color.h"

namespace app {
namespace {

ShapeCueState state(ShapeRole role, double force) {
  ShapeCueState s;
  s.role = role;
  s.force = force;
  return s;
}

TEST(shape_color, EachRoleItsOwnColourUnloaded) {
  const ColorCues c;
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::Obstacle, 0)), c.shapeColor);
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::InstrumentJaw, 0)), c.instrumentColor);
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::InstrumentShaft, 0)), c.shaftColor);
  ShapeCueState needle;
  needle.loadFraction = 0.5;
  EXPECT_EQ(shapeCueColor(c, needle), c.needleColor);
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::Needle, 0)), c.needleColor);  // no load fraction yet
}

// Defaults: jaws orange in full at 5 N (steel up to 2.5 N), obstacles pink at 2 N, the needle
// red at breakage (from 0.8 of it); the shaft never changes.
TEST(shape_color, LoadsShiftTheColours) {
  const ColorCues c;
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::InstrumentJaw, 2.5)), c.instrumentColor);
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::InstrumentJaw, 5.0)), c.instrumentForce.color);
  const Rgb jaw = shapeCueColor(c, state(ShapeRole::InstrumentJaw, 3.75));
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(jaw[i], 0.5f * (c.instrumentColor[i] + c.instrumentForce.color[i]));
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::Obstacle, 2.0)), c.obstacleForce.color);
  const Rgb dome = shapeCueColor(c, state(ShapeRole::Obstacle, 1.0));
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(dome[i], 0.5f * (c.shapeColor[i] + c.obstacleForce.color[i]));
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::InstrumentShaft, 50.0)), c.shaftColor);
  ShapeCueState needle;
  needle.loadFraction = 0.9;
  const Rgb n = shapeCueColor(c, needle);
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(n[i], 0.5f * (c.needleColor[i] + c.needleLoad.color[i]));
  needle.loadFraction = 1.2;
  EXPECT_EQ(shapeCueColor(c, needle), c.needleLoad.color);
}

TEST(shape_color, SwitchedOffCuesKeepTheOwnColours) {
  ColorCues c;
  c.instrumentForce.enabled = c.obstacleForce.enabled = c.needleLoad.enabled = false;
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::InstrumentJaw, 50)), c.instrumentColor);
  EXPECT_EQ(shapeCueColor(c, state(ShapeRole::Obstacle, 50)), c.shapeColor);
  ShapeCueState needle;
  needle.loadFraction = 1.0;
  EXPECT_EQ(shapeCueColor(c, needle), c.needleColor);
}

}  // namespace
}  // namespace app
