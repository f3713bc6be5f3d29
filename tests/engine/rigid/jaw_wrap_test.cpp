// A thread draped over a closed jaw and pulled at both ends is held by contact and friction
// alone: the capstan (Euler-Eytelwein) limit T2 / T1 = e^(mu theta) with theta = pi over the
// upper jaw's round back (data/reference/analytic.md).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

constexpr Real kHold = 1.0;  // tension on the holding end [N]

// Closed driver jaws along y (opening along z) with a thread laid half round the upper
// jaw (axis at z = jaw radius) with 5 mm vertical tails; the holding end (node 0, x < 0) pulled
// with 1 N, the other with `ratio` N. Returns how far the holding end slid in `duration`
// (stopping past 2 mm).
Real slid(Real ratio, Real duration) {
  World world(test::weightlessDamped());
  InstrumentDef def = test::driverAt(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), 0);
  const int driver = world.addInstrument(def);
  ThreadDef d = test::drapedOverUpperJaw(def.geometry);
  // Both ends start at 1 N (balanced); the loading end's extra ramps in over 0.1 s.
  d.loads.push_back({0, Vec3(0, 0, -kHold), Vec3::Zero(), 0, 0});
  d.loads.push_back({-1, Vec3(0, 0, -kHold), Vec3::Zero(), 0, 0});
  d.loads.push_back({-1, Vec3(0, 0, -(ratio - 1) * kHold), Vec3::Zero(), 0.1, 0});
  world.createThread(d);

  const Vec3 start = world.threads()[0].nodes().front().x;
  Real penetration = 0, force = 0;
  while (world.time() < duration) {
    const StepReport r = world.step();
    EXPECT_EQ(r.nanCount, 0);
    EXPECT_FALSE(r.diverged);
    penetration = std::max(penetration, r.maxShapePenetration);
    force = world.instrument(driver).contactForce;
    // Slid off: a free thread pulled by newtons flies; the slip is what was to be seen.
    if ((world.threads()[0].nodes().front().x - start).norm() > 2e-3) break;
  }
  EXPECT_LT(penetration, 0.1 * 0.5 * d.material.collisionDiameter);
  const Real moved = (world.threads()[0].nodes().front().x - start).norm();
  std::printf("jaw wrap: ratio %.2f (limit %.3f): holding end slid %.3e m, contact force on the jaws %.3f N\n",
              ratio, std::exp(def.friction * kPi), moved, force);
  return moved;
}

// mu = 0.3: the limit is e^(0.3 pi) = 2.566. At 0.8 of it the thread sticks (measured: the end
// settles by 19 um as the wrap takes the load, under 0.1 mm); at 1.3 of it it slides off.
TEST(JawWrap, HeldBelowTheCapstanLimitSlidesAbove) {
  const Real limit = std::exp(0.3 * kPi);
  EXPECT_LT(slid(0.8 * limit, 0.4), 1e-4);
  EXPECT_GT(slid(1.3 * limit, 0.4), 2e-3);
}

}  // namespace
}  // namespace engine
