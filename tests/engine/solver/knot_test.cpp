// A loosely pre-tied overhand knot in the real thread (Jourdes 2022, Figure 9 set-up): it must
// stay a knot, with its strands apart, as its stiff rest shape relaxes under a light pull.
// Scene: assets/scenes/knot-relax.yaml.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "engine/topology/knot_invariants.h"
#include "engine/topology/thread_curve.h"
#include "tests/engine/scene/scene_test_support.h"

namespace engine {
namespace {

KnotInvariants knotOf(const Thread& t) { return openCurveInvariants(threadCenterline(t, 1)); }

// The knot as given, with a straight rest shape, stores about 1e-4 J of bending energy in a few
// milligrams of thread: released at once it springs open at tens of m/s in its first step and
// the strands pass through each other. Started stress-free and relaxed over 0.4 s
// (ThreadDef::shapeRelaxTime) it settles into a loose knot of the stiff thread, held by contact.
TEST(Knot, PreTiedKnotRelaxesIntoALooseKnotOfTheRealThread) {
  const Scene scene = test::loadOk("assets/scenes/knot-relax.yaml");
  ASSERT_EQ(scene.threads.size(), 1u);
  World world(scene.world);
  world.createThread(scene.threads[0]);
  const KnotInvariants before = knotOf(world.threads()[0]);
  Real penetration = 0;
  int minContacts = 1 << 30;
  while (world.time() < scene.duration - 1e-9) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    penetration = std::max(penetration, r.maxThreadPenetration);
    if (world.time() > 0.1) minContacts = std::min(minContacts, r.contacts);
  }
  const KnotInvariants after = knotOf(world.threads()[0]);
  const Real radius = 0.5 * scene.threads[0].material.collisionDiameter;
  std::printf("pre-tied knot: %s (det %lld) -> %s (det %lld), contacts at least %d after 0.1 s, "
              "max self-penetration %.2e m\n",
              knotTypeName(before.type), static_cast<long long>(before.determinant), knotTypeName(after.type),
              static_cast<long long>(after.determinant), minContacts, penetration);
  EXPECT_NE(before.type, KnotType::Unknot);
  EXPECT_TRUE(after.sameKnot(before));
  EXPECT_GT(minContacts, 0) << "the strands let go of each other";
  // A step that ends with a contact deeper than 10% of the radius is redone in halves.
  EXPECT_LT(penetration, 0.1 * radius * 1.01);
}

// The contrast: the same knot with its straight rest shape from the first step does not survive.
TEST(Knot, PreTiedKnotReleasedAtOnceSpringsOpen) {
  const Scene scene = test::loadOk("assets/scenes/knot-relax.yaml", {"thread.shape_relax_time=0"});
  ASSERT_EQ(scene.threads.size(), 1u);
  World world(scene.world);
  world.createThread(scene.threads[0]);
  const KnotInvariants before = knotOf(world.threads()[0]);
  Real elongation = 0;
  while (world.time() < scene.duration - 1e-9) elongation = std::max(elongation, world.step().maxElongation);
  const KnotInvariants after = knotOf(world.threads()[0]);
  std::printf("knot released at once: %s -> %s, max elongation %.3f\n", knotTypeName(before.type),
              knotTypeName(after.type), elongation);
  EXPECT_FALSE(after.sameKnot(before));
}

// Figure 9: the relaxed knot pulled by both ends with a force rising to 10 N over 2 s, then held.
struct Tightening {
  KnotInvariants before, after;
  Real penetration = 0, maxTension = 0, radius = 0;
  int nan = 0;
  Real holdStartEnergy = 0, holdEndEnergy = 0, holdPeakEnergy = 0;
};

Tightening tighten(const std::vector<std::string>& overrides) {
  const Scene scene = test::loadOk("assets/scenes/knot-tighten.yaml", overrides);
  Tightening out;
  if (scene.threads.size() != 1) return out;
  World world(scene.world);
  world.createThread(scene.threads[0]);
  out.radius = 0.5 * scene.threads[0].material.collisionDiameter;
  out.before = knotOf(world.threads()[0]);
  const Real holdStart = 2.6 + 0.05;  // the ramp ends at 2.6 s; its last transient passes first
  while (world.time() < scene.duration - 1e-9) {
    const StepReport r = world.step();
    out.nan += r.nanCount;
    out.penetration = std::max(out.penetration, r.maxThreadPenetration);
    out.maxTension = std::max(out.maxTension, r.maxTension);
    const Real kinetic = world.energy().kinetic;
    if (world.time() >= holdStart && out.holdStartEnergy == 0) out.holdStartEnergy = kinetic;
    if (world.time() >= holdStart) out.holdPeakEnergy = std::max(out.holdPeakEnergy, kinetic);
    out.holdEndEnergy = kinetic;
  }
  EXPECT_EQ(world.threads().size(), 1u) << "the thread broke";
  out.after = knotOf(world.threads()[0]);
  std::printf("tightened: %s -> %s, peak tension %.2f N, max self-penetration %.2e m (%.1f%% of r), kinetic "
              "energy held at 10 N: %.2e J -> %.2e J (peak %.2e J)\n",
              knotTypeName(out.before.type), knotTypeName(out.after.type), out.maxTension, out.penetration,
              100 * out.penetration / out.radius, out.holdStartEnergy, out.holdEndEnergy, out.holdPeakEnergy);
  return out;
}

TEST(Knot, TightensTo10NAndStaysTheSameKnotInTheRealThread) {
  const Tightening t = tighten({});
  EXPECT_EQ(t.nan, 0);
  EXPECT_NE(t.before.type, KnotType::Unknot);
  EXPECT_TRUE(t.after.sameKnot(t.before));
  EXPECT_GT(t.maxTension, 9.9);  // the pull reached the knot
  EXPECT_LT(t.penetration, 0.1 * t.radius);
  // No jitter: held at 10 N the knot comes to rest; its kinetic energy never climbs back above
  // where the hold began and ends below it.
  EXPECT_LE(t.holdPeakEnergy, t.holdStartEnergy * 1.01 + 1e-20);  // measured: the peak is the start
  EXPECT_LT(t.holdEndEnergy, t.holdStartEnergy);
}

TEST(Knot, TightensTo10NAndStaysTheSameKnotWithThePapersParameters) {
  // The inflated thread (Jourdes 2022, section 4: 1.5 mm, E = 3 GPa, 0.4 mm collision diameter)
  // is 570 times stiffer in bending: in the 5 mm knot its relaxing rest shape alone breaks it, so
  // the knot is 12 mm round, 1.2 mm between strands, in 12 cm of thread (1 mm segments).
  const Tightening t = tighten({"thread.material=paper-vicryl-3-0", "thread.length=0.12",
                                "thread.shape={type: overhand_knot, size: 0.012, clearance: 1.2e-3}"});
  EXPECT_EQ(t.nan, 0);
  EXPECT_TRUE(t.after.sameKnot(t.before));
  EXPECT_GT(t.maxTension, 9.9);
  EXPECT_LT(t.penetration, 0.1 * t.radius);
  EXPECT_LE(t.holdPeakEnergy, t.holdStartEnergy * 1.01 + 1e-20);  // measured: the peak is the start
  EXPECT_LT(t.holdEndEnergy, t.holdStartEnergy);
}

// The relaxed knot's ends dragged apart at 0.5 m/s: the strands sweep 0.5 mm, four radii, per
// step through the knot. Measured: still the left trefoil, no NaN; the deepest self-penetration
// is 3.7e-6 m (3% of r), 1.2e-6 m once held. Before steps were redone for contacts found deep
// at their end that no row held (World::checkNewContacts), 1.02e-4 m (0.82 r) for 2 steps.
TEST(Knot, FastPullOfTheKnotStaysStable) {
  const Scene scene = test::loadOk("assets/scenes/knot-fast-pull.yaml");
  ASSERT_EQ(scene.threads.size(), 1u);
  World world(scene.world);
  world.createThread(scene.threads[0]);
  const Real radius = 0.5 * scene.threads[0].material.collisionDiameter;
  const KnotInvariants before = knotOf(world.threads()[0]);
  Real penetration = 0, held = 0;
  while (world.time() < scene.duration - 1e-9) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    penetration = std::max(penetration, r.maxThreadPenetration);
    if (world.time() > 0.65) held = std::max(held, r.maxThreadPenetration);
  }
  ASSERT_EQ(world.threads().size(), 1u) << "the thread broke";
  std::printf("fast pull: self-penetration at most %.2e m, %.2e m once held\n", penetration, held);
  EXPECT_TRUE(knotOf(world.threads()[0]).sameKnot(before));
  EXPECT_LT(penetration, 0.1 * radius);
  EXPECT_LT(held, 0.1 * radius);
}

}  // namespace
}  // namespace engine
