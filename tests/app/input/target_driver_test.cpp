#include "app/input/target_driver.h"

#include <gtest/gtest.h>

namespace app {
namespace {

engine::World pendulum() {
  engine::WorldDef def;
  engine::World world(def);
  engine::ThreadDef t;
  t.length = 0.12;
  t.segments = 12;
  t.clamps.push_back({0, true, false});
  world.createThread(t);
  return world;
}

TEST(target_driver, ClosedJawHoldsTheEndAndMovesItToTheTarget) {
  engine::World world = pendulum();
  TargetDriver driver(world);
  EXPECT_EQ(driver.binding(Hand::Left).node, 0);
  EXPECT_EQ(driver.binding(Hand::Right).node, 12);
  TargetPair targets = driver.initialTargets(world);
  EXPECT_NEAR((targets[1].position - engine::Vec3(0.12, 0, 0)).norm(), 0, 1e-12);
  // Right jaw closed, target 2 cm in and 2 cm up (the thread slackens): the end follows at
  // most maxSpeed and then stays there.
  targets[1].jaw = 0;
  targets[1].position += engine::Vec3(-0.02, 0, 0.02);
  for (int i = 0; i < 200; ++i) {
    driver.apply(targets, world);
    world.step();
    driver.afterStep(world);
  }
  EXPECT_TRUE(driver.holding(Hand::Right));
  EXPECT_NEAR((world.threads()[0].nodes().back().x - targets[1].position).norm(), 0, 1e-9);
  // Opened: released, the end is free again and moves away from the target.
  targets[1].jaw = kJawOpen;
  for (int i = 0; i < 100; ++i) {
    driver.apply(targets, world);
    world.step();
  }
  EXPECT_FALSE(driver.holding(Hand::Right));
  EXPECT_FALSE(world.threads()[0].nodes().back().fixedPosition);
  EXPECT_GT((world.threads()[0].nodes().back().x - targets[1].position).norm(), 1e-4);
  EXPECT_TRUE(world.threads()[0].nodes()[0].fixedPosition);  // the clamp is untouched
}

TEST(target_driver, PulledPastRuptureTheHandKeepsItsPiece) {
  engine::World world = pendulum();
  TargetDriver driver(world);
  TargetPair targets = driver.initialTargets(world);
  targets[1].jaw = 0;
  targets[1].position += engine::Vec3(0.02, 0, 0);  // the straight thread must stretch: it breaks
  for (int i = 0; i < 100; ++i) {
    driver.apply(targets, world);
    world.step();
    driver.afterStep(world);
  }
  ASSERT_GE(world.threads().size(), 2u);
  const NodeBinding& b = driver.binding(Hand::Right);
  ASSERT_GT(b.thread, 0);
  EXPECT_EQ(b.node, world.threads()[b.thread].nodeCount() - 1);
  EXPECT_NEAR((world.threads()[b.thread].nodes().back().x - targets[1].position).norm(), 0, 1e-9);
  EXPECT_EQ(driver.binding(Hand::Left).thread, 0);
}

TEST(target_driver, OpenJawsLeaveTheSceneAlone) {
  engine::World a = pendulum(), b = pendulum();
  TargetDriver driver(a);
  TargetPair targets = driver.initialTargets(a);
  targets[0].position += engine::Vec3(0.05, 0, 0);
  for (int i = 0; i < 50; ++i) {
    driver.apply(targets, a);
    a.step();
    b.step();
  }
  EXPECT_EQ(a.stateHash(), b.stateHash());
}

// Bound to an engine instrument, a hand's target drives it: closing the jaw over the thread's
// end grasps it (the engine's attachment, no node pinning), moving carries it, opening lets go.
TEST(target_driver, BoundInstrumentGraspsThroughTheEngine) {
  engine::WorldDef def;
  def.gravity.setZero();
  engine::World world(def);
  engine::ThreadDef t;
  t.length = 0.02;
  t.segments = 10;
  world.createThread(t);
  engine::InstrumentDef d;
  // Jaws along -z over the thread's far end, closing across it (opening along y).
  engine::Mat3 R;
  R << -engine::Vec3::UnitZ(), -engine::Vec3::UnitX(), engine::Vec3::UnitY();
  d.pose.orientation = engine::Quat(R);
  d.pose.tip = engine::Vec3(0.02, 0, -0.005);
  d.pose.jaw = kJawOpen;
  const int id = world.addInstrument(d);
  TargetDriver driver(world, {id, -1, -1});
  EXPECT_EQ(driver.instrument(exercises::Instrument::LeftDriver), id);
  exercises::InstrumentTargets targets = restingTargets(driver, world);
  InstrumentTarget& left = targets[static_cast<int>(exercises::Instrument::LeftDriver)];
  EXPECT_NEAR((left.position - d.pose.tip).norm(), 0, 1e-15);
  left.jaw = 0;
  for (int i = 0; i < 60; ++i) stepWithTargets(driver, targets, world);
  ASSERT_TRUE(driver.holding(Hand::Left));
  EXPECT_FALSE(world.threads()[0].nodes().back().fixedPosition);
  const engine::Grasp g = world.instrument(id).grasp;
  left.position += engine::Vec3(0, 0, 0.01);
  for (int i = 0; i < 60; ++i) stepWithTargets(driver, targets, world);
  const engine::InstrumentState& s = world.instrument(id);
  EXPECT_NEAR((s.pose.tip - left.position).norm(), 0, 1e-12);
  const engine::Vec3 held = engine::contactCurve(world.threads()[0], g.segment, false).position(g.u);
  EXPECT_LT((held - (s.pose.tip + s.pose.orientation * g.anchor)).norm(), 1e-6);
  left.jaw = kJawOpen;
  for (int i = 0; i < 30; ++i) stepWithTargets(driver, targets, world);
  EXPECT_FALSE(driver.holding(Hand::Left));
}

}  // namespace
}  // namespace app
