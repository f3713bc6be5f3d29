// The kinematic instrument itself: range and speed limits, its capsules, the World API's
// events and the state hash.
#include <gtest/gtest.h>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// A teleported target is followed at the speed limits, and the jaw stays in [0, 0.6].
TEST(Instrument, FollowsATeleportedTargetWithinItsLimits) {
  InstrumentDef def;
  def.pose.jaw = 0.3;
  InstrumentPose target;
  target.tip = Vec3(1, 0, 0);
  target.orientation = Quat(Eigen::AngleAxis<Real>(1.0, Vec3::UnitZ()));
  target.jaw = 2.0;
  const Real h = 1e-3;
  InstrumentPose p = def.pose;
  for (int s = 0; s < 100; ++s) {
    const InstrumentPose next = limitedStep(def, p, target, h);
    EXPECT_NEAR((next.tip - p.tip).norm(), def.maxSpeed * h, 1e-15);
    EXPECT_LE(next.orientation.angularDistance(p.orientation), def.maxAngularSpeed * h + 1e-12);
    EXPECT_LE(std::abs(next.jaw - p.jaw), def.maxJawSpeed * h + 1e-15);
    EXPECT_LE(next.jaw, def.maxJaw);
    p = next;
  }
  EXPECT_NEAR(p.tip.x(), 100 * def.maxSpeed * h, 1e-12);
  EXPECT_NEAR(p.orientation.angularDistance(target.orientation), 0, 1e-9);  // 1 rad at 10 rad/s
  EXPECT_EQ(p.jaw, def.maxJaw);
  target.jaw = -1;
  for (int s = 0; s < 100; ++s) p = limitedStep(def, p, target, h);
  EXPECT_EQ(p.jaw, 0);
}

// Closed, the jaws touch along the middle axis; open by a, their tips part by about
// 2 L sin(a/2); each capsule's velocity is its own rigid motion.
TEST(Instrument, JawCapsulesOpenAboutTheHinge) {
  InstrumentDef def;
  const InstrumentGeometry& g = def.geometry;
  InstrumentPose closed;
  const InstrumentShapes c = instrumentShapes(def, closed, closed, 0);
  EXPECT_NEAR(c[1].closest(Vec3(-0.5 * g.jawLength, 0, 0)).distance, 0, 1e-15);
  EXPECT_NEAR(c[2].closest(Vec3(-0.5 * g.jawLength, 0, 0)).distance, 0, 1e-15);
  EXPECT_NEAR(c[0].closest(Vec3(-g.jawLength, 0, 0)).distance, 0, 1e-15);  // the shaft's cap reaches the hinge
  InstrumentPose open = closed;
  open.jaw = 0.6;
  const Real h = 1e-3;
  const InstrumentShapes o = instrumentShapes(def, closed, open, h);
  const InstrumentShapes o1 = instrumentShapes(def, open, open, 0);
  // The upper jaw's far end (its axis end point) moves from where it was to where it will be.
  const Vec3 end0 = c[1].pose.toWorld(Vec3(0, 0, c[1].halfLength));
  const Vec3 end1 = o1[1].pose.toWorld(Vec3(0, 0, o1[1].halfLength));
  const Vec3 predicted = end0 + h * o[1].velocityAt(end0);
  std::printf("jaw: tip end moved %.3e m, first-order prediction off by %.2e m\n", (end1 - end0).norm(),
              (predicted - end1).norm());
  EXPECT_LT((predicted - end1).norm(), 0.2 * (end1 - end0).norm());  // a chord of a 0.3 rad arc
  EXPECT_EQ(o[0].velocity.norm(), 0);  // the shaft stays
}

// Removing an instrument that holds the thread drops it (an event); the hash covers poses.
TEST(Instrument, RemovalDropsAndTheHashCoversPoses) {
  WorldDef w;
  w.gravity.setZero();
  auto build = [&](World& world) {
    ThreadDef d;
    d.material = test::vicryl30();
    d.length = 0.02;
    d.segments = 20;
    d.start = Vec3(-0.01, 0, 0);
    world.createThread(d);
    return world.addInstrument(test::driverAt(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), 0.16));
  };
  World a(w), b(w);
  const int ia = build(a), ib = build(b);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  InstrumentPose t = a.instrument(ia).pose;
  t.jaw = 0;
  a.setInstrumentTarget(ia, t);
  b.setInstrumentTarget(ib, t);
  for (int s = 0; s < 5; ++s) a.step(), b.step();
  EXPECT_EQ(a.stateHash(), b.stateHash());
  ASSERT_TRUE(a.instrument(ia).grasp.active());
  t.tip.z() += 1e-3;
  a.setInstrumentTarget(ia, t);
  b.setInstrumentTarget(ib, InstrumentPose{t.tip + Vec3(0, 1e-6, 0), t.orientation, t.jaw});
  a.step();
  b.step();
  EXPECT_NE(a.stateHash(), b.stateHash());

  a.removeInstrument(ia);
  EXPECT_FALSE(a.hasInstrument(ia));
  ASSERT_EQ(a.instrumentEvents().size(), 1u);
  EXPECT_EQ(a.instrumentEvents()[0].kind, InstrumentEventKind::Drop);
  EXPECT_EQ(a.collisionShapes().size(), 0u);
  a.step();
  EXPECT_TRUE(a.instrumentEvents().empty());
}

// An instrument's definition is checked like a thread's.
TEST(Instrument, ValidationNamesTheProblem) {
  InstrumentDef d;
  EXPECT_EQ(validateInstrumentDef(d), "");
  d.graspAngle = 0.7;
  EXPECT_NE(validateInstrumentDef(d).find("grasp angle"), std::string::npos);
  d = InstrumentDef{};
  d.geometry.jawRadius = -1;
  EXPECT_NE(validateInstrumentDef(d).find("dimensions"), std::string::npos);
}

}  // namespace
}  // namespace engine
