// The snapshot's shape cues from a world: roles, the instruments' obstacle forces and the
// obstacles' force from them, against the engine's instrument-obstacle contacts.

#include <gtest/gtest.h>

#include "app/render/snapshot.h"
#include "instrument_scene.h"

namespace app {
namespace {

// The driver's tip 2.5 mm into the crown along its 45-degree jaws. The upper jaw's axis ends
// (1.77, 0, -0.35) mm from the crown, 0.34 mm under the skin of the 90 mm sphere: 1.34 mm of
// overlap. The lower jaw's axis ends (0.35, 0, -1.77) mm from it, through the skin into the 3 mm
// wall, so its deepest point is mid-wall: 1 + 1.5 mm. Facets lie within 0.1 mm of the sphere.
TEST(snapshot, ShapeCuesCarryTheInstrumentObstacleForces) {
  const auto world = testing_scene::domeWithDriver(2.5e-3);
  const WorldSnapshot s = takeSnapshot(*world);
  ASSERT_EQ(s.shapes.size(), 4u);  // the dome, then the driver's shaft and jaws
  ASSERT_EQ(s.shapeCues.size(), 4u);
  EXPECT_EQ(s.shapeCues[0].role, ShapeRole::Obstacle);
  EXPECT_EQ(s.shapeCues[0].instrument, -1);
  EXPECT_EQ(s.shapeCues[1].role, ShapeRole::InstrumentShaft);
  EXPECT_EQ(s.shapeCues[2].role, ShapeRole::InstrumentJaw);
  EXPECT_EQ(s.shapeCues[3].role, ShapeRole::InstrumentJaw);
  for (const ShapeCueState& c : s.shapeCues) EXPECT_FALSE(c.loadFraction);

  // Both jaws overlap the dome; the same contacts as the engine function on the same shapes.
  const std::span<const engine::Shape> all(s.shapes);
  const auto direct = engine::instrumentObstacleContacts(all.subspan(1), all.first(1), {});
  ASSERT_EQ(s.obstacleContacts.size(), 2u);
  ASSERT_EQ(direct.size(), 2u);
  double sum = 0;
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(s.obstacleContacts[k].capsule, direct[k].capsule + 1);  // indexes the snapshot's shapes
    EXPECT_EQ(s.obstacleContacts[k].shape, 0);
    EXPECT_EQ(s.obstacleContacts[k].force, direct[k].force);
    EXPECT_NEAR(s.obstacleContacts[k].depth, k == 0 ? 1.34e-3 : 2.5e-3, 0.1e-3);
    sum += direct[k].force;
  }
  ASSERT_EQ(s.instruments.size(), 1u);
  EXPECT_EQ(s.instruments[0].threadForce, 0);  // no thread
  EXPECT_EQ(s.instruments[0].obstacleForce, sum);
  EXPECT_EQ(s.shapeCues[0].force, sum);
  for (int k = 1; k < 4; ++k) EXPECT_EQ(s.shapeCues[k].force, sum);

  // Lifted clear: no contact, no force.
  const WorldSnapshot clear = takeSnapshot(*testing_scene::domeWithDriver(-5e-3));
  EXPECT_TRUE(clear.obstacleContacts.empty());
  EXPECT_EQ(clear.shapeCues[0].force, 0);
  EXPECT_EQ(clear.instruments[0].force(), 0);
}

// The penalty stiffness is the caller's: twice the stiffness, twice the force.
// A needle's chord capsules follow the instrument's: each has the Needle role and its needle's
// load fraction (0 at rest: nothing loads a free needle), so the renderer draws it in the needle cue.
TEST(snapshot, NeedleCapsulesCarryTheNeedleLoad) {
  const auto world = testing_scene::domeWithDriver(-4e-3);
  engine::NeedleDef def;  // SH-1
  def.pose.position = engine::Vec3(0.03, 0, 0.1);
  const int needle = world->addNeedle(def);
  const WorldSnapshot s = takeSnapshot(*world);
  const int capsules = engine::needleCapsuleCount(def);
  EXPECT_EQ(capsules, 30);  // README, Needle: a sagitta under 5% of the wire radius
  ASSERT_EQ(s.shapeCues.size(), static_cast<std::size_t>(4 + capsules));
  EXPECT_EQ(s.shapeCues[3].role, ShapeRole::InstrumentJaw);
  for (int i = 4; i < 4 + capsules; ++i) {
    EXPECT_EQ(s.shapeCues[i].role, ShapeRole::Needle);
    ASSERT_TRUE(s.shapeCues[i].loadFraction);
    EXPECT_EQ(*s.shapeCues[i].loadFraction, world->needle(needle).loadFraction);
  }
  EXPECT_EQ(world->needle(needle).loadFraction, 0.0);
}

TEST(snapshot, ObstacleStiffnessIsAParameter) {
  const auto world = testing_scene::domeWithDriver(2.5e-3);
  engine::ObstacleContactSettings stiff;
  stiff.stiffness = 2 * engine::ObstacleContactSettings{}.stiffness;
  EXPECT_DOUBLE_EQ(takeSnapshot(*world, stiff).shapeCues[0].force, 2 * takeSnapshot(*world).shapeCues[0].force);
}

}  // namespace
}  // namespace app
