// Releasing: opening the jaws removes the attachment and the thread falls freely.
#include <gtest/gtest.h>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// A 3 cm thread hanging under gravity from a driver that holds its top end at the tip of its
// vertical jaws; the jaws open: a Release event, no grasp, and the centre of mass falls as
// g t^2 / 2 (no contact touches the thread below the tip).
TEST(Release, OpenedJawsLetTheThreadFall) {
  WorldDef w;
  World world(w);
  ThreadDef d;
  d.material = test::vicryl30();
  d.length = 0.03;
  d.segments = 30;
  d.start = Vec3(0, 0, -2e-4);
  d.direction = -Vec3::UnitZ();
  world.createThread(d);
  // Jaws pointing down (x = -z), opening sideways (z = y): the tip is 0.2 mm above the thread.
  InstrumentDef def;
  def.pose.orientation = test::jawFrame(-Vec3::UnitZ(), Vec3::UnitY());
  def.pose.jaw = 0.16;
  const int driver = world.addInstrument(def);
  InstrumentPose target = def.pose;
  target.jaw = 0;
  world.setInstrumentTarget(driver, target);
  for (int s = 0; s < 100; ++s) ASSERT_EQ(world.step().nanCount, 0);
  ASSERT_TRUE(world.instrument(driver).grasp.active());
  EXPECT_EQ(world.instrument(driver).grasp.segment, 0);
  // Hanging from the tip: the grasped end is there and holds the thread's weight.
  const Real weight = world.threads()[0].material().linearDensity() * d.length * 9.81;
  std::printf("release: holding %.3e N (weight %.3e N)\n", world.instrument(driver).graspForce, weight);
  EXPECT_NEAR(world.instrument(driver).graspForce, weight, 0.02 * weight);

  target.jaw = 0.6;
  world.setInstrumentTarget(driver, target);
  // Opening at 10 rad/s, the jaw passes the grasp angle in the 15th step: released at its end.
  int steps = 0;
  while (world.instrumentEvents().empty() && steps < 30) {
    EXPECT_TRUE(world.instrument(driver).grasp.active());
    world.step();
    ++steps;
  }
  EXPECT_EQ(steps, 15);
  ASSERT_EQ(world.instrumentEvents().size(), 1u);
  EXPECT_EQ(world.instrumentEvents()[0].kind, InstrumentEventKind::Release);
  EXPECT_FALSE(world.instrument(driver).grasp.active());

  const Vec3 c0 = test::centreOfMass(world.threads()[0]);
  Vec3 v0 = Vec3::Zero();
  Real m = 0;
  for (const ThreadNode& n : world.threads()[0].nodes()) v0 += n.mass * n.v, m += n.mass;
  v0 /= m;
  const Real t0 = world.time(), h = w.timeStep;
  int contacts = 0;
  while (world.time() < t0 + 0.03 - 0.5 * h) contacts += world.step().contacts;
  const Real t = world.time() - t0;
  const Vec3 c = test::centreOfMass(world.threads()[0]);
  const Vec3 expected = c0 + v0 * t + 0.5 * t * t * w.gravity;
  std::printf("release: centre of mass fell %.4e m in %.3f s (g t^2/2 + v0 t: %.4e m), off by %.2e m\n",
              c0.z() - c.z(), t, c0.z() - expected.z(), (c - expected).norm());
  EXPECT_EQ(contacts, 0);
  // Backward Euler lags the exact parabola by g h t / 2 (1.5e-4 m here); internal forces sum to
  // zero, so nothing else moves the centre of mass.
  EXPECT_NEAR((c - expected).norm(), 0.5 * 9.81 * h * t, 1e-3 * 0.5 * 9.81 * h * t);
}

}  // namespace
}  // namespace engine
