// Contacts on a moving surface: the gap closes relative to the surface and friction acts on the
// relative sliding (Jourdes 2022, section 3.4, with the shape point's velocity in the targets).
#include <gtest/gtest.h>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// A 2 cm, 20-segment thread lying across a driver's horizontal 8 mm shaft (axis y, its middle at
// y = 0), under gravity; the driver moves at most `speed`.
struct ThreadOnShaft {
  World world{WorldDef{}};
  InstrumentDef def;
  ThreadDef thread;
  int driver = -1;
  Real r = 0;

  explicit ThreadOnShaft(Real speed) {
    def.maxSpeed = speed;
    def.pose.orientation = test::jawFrame(Vec3::UnitY(), Vec3::UnitZ());
    // The shaft spans local x in [-jaw - r - length, -jaw - r].
    const InstrumentGeometry& g = def.geometry;
    def.pose.tip = Vec3(0, g.jawLength + g.shaftRadius + 0.5 * g.shaftLength, 0);
    driver = world.addInstrument(def);
    thread.material = test::vicryl30();
    r = 0.5 * thread.material.collisionDiameter;
    thread.length = 0.02;
    thread.segments = 20;
    thread.start = Vec3(-0.01, 0, g.shaftRadius + r);
    world.createThread(thread);
  }
};

// A 2 cm thread lying across a driver's horizontal 8 mm shaft (axis y), under gravity; the
// shaft rises at its 0.1 m/s speed limit (a target 1 m above): the thread is lifted with it,
// never through it, and where it touches it moves with the shaft.
TEST(MovingContact, ThreadOnARisingCapsuleIsLifted) {
  ThreadOnShaft scene(0.1);
  World& world = scene.world;
  const InstrumentDef& def = scene.def;
  const InstrumentGeometry& g = def.geometry;
  const ThreadDef& d = scene.thread;
  const Real r = scene.r;
  const int driver = scene.driver;
  const WorldDef& w = world.def();
  InstrumentPose up = def.pose;
  up.tip.z() += 1;
  world.setInstrumentTarget(driver, up);

  Real lowest = 1, penetration = 0;
  while (world.time() < 0.2 - 0.5 * w.timeStep) {
    const StepReport rep = world.step();
    ASSERT_EQ(rep.nanCount, 0);
    ASSERT_FALSE(rep.diverged);
    penetration = std::max(penetration, rep.maxShapePenetration);
    const Real axis = world.instrument(driver).pose.tip.z();
    lowest = std::min(lowest, world.threads()[0].nodes()[10].x.z() - axis - g.shaftRadius - r);
  }
  const InstrumentState& s = world.instrument(driver);
  const ThreadNode& middle = world.threads()[0].nodes()[10];
  std::printf("moving contact: shaft rose %.4f m, thread middle %.4f m; middle at %.2e m off the surface at worst, "
              "velocity (%.2e, %.2e, %.5f) m/s, max penetration %.2e m, contact force %.3e N\n",
              s.pose.tip.z(), middle.x.z() - d.start.z(), lowest, middle.v.x(), middle.v.y(), middle.v.z(), penetration,
              s.contactForce);
  EXPECT_NEAR(s.pose.tip.z(), 0.02, 1e-9);  // 0.1 m/s for 0.2 s
  EXPECT_NEAR(middle.x.z() - d.start.z(), 0.02, 0.1 * r);
  // No tunnelling: the contacts' allowance, a tenth of the thread radius.
  EXPECT_GT(lowest, -0.1 * r);
  EXPECT_LT(penetration, 0.1 * r);
  // At the contact the thread moves with the surface: 0.1 m/s up, no sliding.
  EXPECT_NEAR(middle.v.z(), 0.1, 1e-3 * 0.1);
  EXPECT_LT(std::hypot(middle.v.x(), middle.v.y()), 1e-3 * 0.1);
  // It carries the thread's weight (and more while the hanging ends are accelerated up).
  const Real weight = d.material.linearDensity() * d.length * 9.81;
  EXPECT_GT(s.contactForce, 0.9 * weight);
}

// The same shaft sliding along its own axis at 0.05 m/s: friction (mu 0.3) drags the thread
// along until it moves with the surface (at most mu g = 2.9 m/s^2: 17 ms to catch up), then it
// rides without sliding.
TEST(MovingContact, FrictionDragsTheThreadAlongASlidingCapsule) {
  ThreadOnShaft scene(0.05);
  World& world = scene.world;
  const InstrumentDef& def = scene.def;
  const int driver = scene.driver;
  const WorldDef& w = world.def();
  InstrumentPose along = def.pose;
  along.tip.y() += 1;
  world.setInstrumentTarget(driver, along);
  Real caughtUp = -1;
  while (world.time() < 0.1 - 0.5 * w.timeStep) {
    ASSERT_EQ(world.step().nanCount, 0);
    if (caughtUp < 0 && world.threads()[0].nodes()[10].v.y() > 0.999 * 0.05) caughtUp = world.time();
  }
  const ThreadNode& middle = world.threads()[0].nodes()[10];
  std::printf("sliding capsule: thread middle caught up at %.3f s (mu g: %.3f s), velocity y %.5f m/s\n", caughtUp,
              0.05 / (0.3 * 9.81), middle.v.y());
  // Not faster than friction allows (the hanging ends load the contact a little more).
  EXPECT_GT(caughtUp, 0.8 * 0.05 / (0.3 * 9.81));
  EXPECT_LT(caughtUp, 0.06);
  EXPECT_NEAR(middle.v.y(), 0.05, 1e-3 * 0.05);
}

}  // namespace
}  // namespace engine
