#include "app/input/console.h"

#include <gtest/gtest.h>

namespace app {
namespace {

MasterSample at(double x, bool clutch = false) {
  MasterSample s;
  s.position = engine::Vec3(x, 0, 0);
  s.clutch = clutch;
  s.jaw = 0.4;
  return s;
}

TEST(console, MotionIsScaledAndTheClutchRepositionsTheMaster) {
  ConsoleHand hand;
  InstrumentTarget t;
  hand.apply(at(0.00), 0.5, t);  // anchors only
  EXPECT_DOUBLE_EQ(t.position.x(), 0.0);
  hand.apply(at(0.04), 0.5, t);
  EXPECT_NEAR(t.position.x(), 0.02, 1e-15);
  hand.apply(at(0.10, true), 0.5, t);  // clutched: the master moves, the instrument stays
  hand.apply(at(0.00, true), 0.5, t);
  EXPECT_NEAR(t.position.x(), 0.02, 1e-15);
  hand.apply(at(0.00), 0.5, t);  // released: re-anchored where the master now is
  hand.apply(at(0.02), 0.5, t);
  EXPECT_NEAR(t.position.x(), 0.03, 1e-15);
  EXPECT_DOUBLE_EQ(t.jaw, 0.4);
}

TEST(console, RotationFollowsOneToOne) {
  ConsoleHand hand;
  InstrumentTarget t;
  MasterSample s = at(0);
  hand.apply(s, 0.5, t);
  s.orientation = engine::Quat(Eigen::AngleAxisd(0.5, engine::Vec3::UnitY()));
  hand.apply(s, 0.5, t);
  EXPECT_NEAR(t.orientation.angularDistance(s.orientation), 0, 1e-12);
}

}  // namespace
}  // namespace app
