// A loosely pre-tied overhand knot in the real thread (Jourdes 2022, Figure 9 set-up): it must
// stay a knot, with its strands apart, as its stiff rest shape relaxes under a light pull.
// Scene: assets/scenes/knot-relax.yaml.

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "engine/topology/knot_invariants.h"

namespace engine {
namespace {

KnotInvariants knotOf(const Thread& t) {
  std::vector<Vec3> points;
  for (const ThreadNode& n : t.nodes()) points.push_back(n.x);
  return openCurveInvariants(points);
}

// The knot as given, with a straight rest shape, stores about 1e-4 J of bending energy in a few
// milligrams of thread: released at once it springs open at tens of m/s in its first step and
// the strands pass through each other. Started stress-free and relaxed over 0.4 s
// (ThreadDef::shapeRelaxTime) it settles into a loose knot of the stiff thread, held by contact.
TEST(Knot, PreTiedKnotRelaxesIntoALooseKnotOfTheRealThread) {
  const SceneLoad load = loadScene("assets/scenes/knot-relax.yaml");
  ASSERT_TRUE(load.scene.has_value());
  const Scene& scene = *load.scene;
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
  const SceneLoad load = loadScene("assets/scenes/knot-relax.yaml", {"thread.shape_relax_time=0"});
  ASSERT_TRUE(load.scene.has_value());
  const Scene& scene = *load.scene;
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

}  // namespace
}  // namespace engine
