// Plectonemes (Jourdes 2022, Figure 7): twist injected at one end of a slack thread turns into
// writhe once the thread buckles, and the strands that wind round each other are held apart by
// self-contact. Scene: assets/scenes/plectoneme.yaml.

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "engine/topology/thread_curve.h"
#include "engine/topology/writhe.h"
#include "tests/engine/scene/scene_test_support.h"

namespace engine {
namespace {

Real threadWrithe(const World& world) { return writhe(threadCenterline(world.threads()[0], 1), false); }

TEST(Plectoneme, TwistedSlackThreadWindsRoundItselfWithoutPassingThrough) {
  const Scene scene = test::loadOk("assets/scenes/plectoneme.yaml");
  ASSERT_EQ(scene.threads.size(), 1u);
  World world(scene.world);
  world.createThread(scene.threads[0]);
  const Real radius = 0.5 * scene.threads[0].material.collisionDiameter;
  Real penetration = 0, writheBefore = 0;
  int firstContactStep = -1;
  const int steps = static_cast<int>(scene.duration / scene.world.timeStep + 0.5);
  for (int s = 0; s < steps; ++s) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0) << "step " << s;
    penetration = std::max(penetration, r.maxThreadPenetration);
    if (r.contacts > 0 && firstContactStep < 0) firstContactStep = s;
    if (s + 1 == steps * 3 / 5) writheBefore = threadWrithe(world);  // t = 3 s, before the buckle
  }
  const Real writheAfter = threadWrithe(world);
  std::printf("plectoneme: first self-contact at t = %.3f s, writhe %.3f at 3 s, %.3f at %.1f s, "
              "max self-penetration %.2e m (radius %.3e m)\n",
              firstContactStep * scene.world.timeStep, writheBefore, writheAfter, scene.duration, penetration,
              radius);
  // Before the buckle the twisted, slack thread is a gentle helix: its writhe stays under half a
  // turn. Once it winds round itself the crossing adds about one unit (a plectoneme's interwound
  // turn contributes close to 1 when the strands are nearly parallel).
  ASSERT_GT(firstContactStep, steps * 3 / 5) << "self-contact before the buckle, or none at all";
  EXPECT_LT(writheBefore, 0.5);
  EXPECT_GT(writheAfter, writheBefore + 0.6);
  EXPECT_GT(world.contacts().size(), 10u);
  // A step that ends with a contact deeper than 10% of the radius is redone in halves (World::
  // advance); what is left is that allowance, and the rounding of the check itself.
  EXPECT_LT(penetration, 0.1 * radius * 1.01);
}

}  // namespace
}  // namespace engine
