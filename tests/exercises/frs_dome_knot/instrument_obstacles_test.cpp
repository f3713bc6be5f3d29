#include "exercises/frs_dome_knot/instrument_obstacles.h"

#include <gtest/gtest.h>

#include "exercises/frs_dome_knot/exercise.h"
#include "exercises/frs_dome_knot/world_builder.h"
#include "tests/exercises/test_support.h"

namespace exercises {
namespace {

// The left driver pushed 1 mm into the dome's skin: it overlaps
// the dome mesh, and the gated query (the mesh only within reach of the outer sphere) gives
// exactly what the full query does; the right driver and the scissors, 2-3 cm up, touch nothing.
TEST(InstrumentObstacles, GatedQueryEqualsTheFullOne) {
  const FrsDomeKnotLoad load = loadFrsDomeKnotConfig("assets/exercises/frs-dome-knot.yaml");
  ASSERT_TRUE(load.config) << test::allErrors(load.errors);
  std::string error;
  std::unique_ptr<FrsDomeKnotExercise> ex = FrsDomeKnotExercise::create(*load.config, error);
  ASSERT_TRUE(ex) << error;
  const engine::Real radius = load.config->geometry.dome.outerRadius();
  const ObstacleSample rest = instrumentObstacles(ex->world(), ex->instruments(), kDomeShape, radius);
  for (int i = 0; i < kInstrumentCount; ++i) {
    EXPECT_FALSE(rest.colliding[i]);
    EXPECT_EQ(rest.force[i], 0.0);
  }
  InstrumentTargets t = ex->restingTargets();
  // The tip to 1 mm inside the outer sphere below it (the mesh's facets lie up to 0.1 mm inside).
  engine::Vec3& tip = target(t, Instrument::LeftDriver).position;
  tip = (radius - 1e-3) * tip.normalized();
  for (int i = 0; i < 150; ++i) ex->step(t);
  const ObstacleSample gated = instrumentObstacles(ex->world(), ex->instruments(), kDomeShape, radius);
  // An outer sphere that reaches everywhere: the mesh is searched for every instrument.
  const ObstacleSample full = instrumentObstacles(ex->world(), ex->instruments(), kDomeShape, 1e9);
  EXPECT_TRUE(gated.colliding[0]);
  EXPECT_GT(gated.force[0], 0.0);
  for (int i = 0; i < kInstrumentCount; ++i) {
    EXPECT_EQ(gated.colliding[i], full.colliding[i]);
    EXPECT_EQ(gated.force[i], full.force[i]);
  }
  EXPECT_EQ(gated.loadMax, full.loadMax);
  EXPECT_FALSE(gated.colliding[1]);
  EXPECT_FALSE(gated.colliding[2]);
  const Metrics m = ex->metrics();
  EXPECT_EQ(m.collisions[0], 1);
  EXPECT_GT(m.collisionTime[0], 0.0);
}

}  // namespace
}  // namespace exercises
