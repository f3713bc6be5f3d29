#include "exercises/frs_dome_knot/exercise.h"

#include <gtest/gtest.h>

#include "tests/exercises/test_support.h"

namespace exercises {
namespace {

std::unique_ptr<FrsDomeKnotExercise> create(const std::optional<engine::ShapeMount>& eyeletMount = {}) {
  const FrsDomeKnotLoad load = loadFrsDomeKnotConfig("assets/exercises/frs-dome-knot.yaml");
  EXPECT_TRUE(load.config) << test::allErrors(load.errors);
  FrsDomeKnotConfig config = load.config.value_or(FrsDomeKnotConfig{});
  config.eyeletMount = eyeletMount;
  std::string error;
  std::unique_ptr<FrsDomeKnotExercise> ex = FrsDomeKnotExercise::create(config, error);
  EXPECT_TRUE(ex) << error;
  return ex;
}

// At rest the suture lies through both eyelets, its needle on the last end, the instruments stay where they start (2-3 cm
// above the thread: no contact, no path) and the knot is read every 50 ms.
TEST(FrsDomeKnotExercise, AtRestTheSutureIsThreaded) {
  std::unique_ptr<FrsDomeKnotExercise> ex = create();
  ASSERT_TRUE(ex);
  const InstrumentTargets rest = ex->restingTargets();
  for (int i = 0; i < 200; ++i) ex->step(rest);
  ex->finish();
  EXPECT_EQ(ex->observations(), 4);
  EXPECT_EQ(ex->progress().phase(), KnotPhase::Threaded);
  EXPECT_EQ(ex->suturePiece(), 0);
  const Metrics m = ex->metrics();
  EXPECT_EQ(m.steps, 200);
  for (int i = 0; i < kInstrumentCount; ++i) {
    EXPECT_EQ(m.pathLength[i], 0.0);
    EXPECT_EQ(m.contactForceMax[i], 0.0);
    EXPECT_EQ(m.collisions[i], 0);
    EXPECT_EQ(m.grasps[i], 0);
  }
  // The SH-1 needle rests beside the last end, the thread on its swage within the contacts'
  // allowance (0.1 thread radius, 12.5 um); nothing bends it.
  ASSERT_TRUE(ex->world().hasNeedle(ex->needle()));
  const engine::NeedleState& needle = ex->world().needle(ex->needle());
  EXPECT_NEAR(needle.def.arcRadius, 0.022 / engine::kPi, 1e-15);
  EXPECT_LT(needle.attachmentError, 1.25e-5);
  EXPECT_LT(needle.loadFraction, 1.0);
  EXPECT_EQ(m.needleBends, 0);
  // Not complete: no score (FLS/FRS), the time penalty is still counted.
  const ExerciseScore s = ex->score();
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.total, 0.0);
  EXPECT_NEAR(s.metrics.time, 0.2, 1e-12);
}

// With eyelet_mount both eyelets sit on springs: the world mounts exactly the eyelet tori, and
// the resting thread (11 mg, mostly on the dome; its whole weight over the stiffness would be
// 0.74 um) moves them less than that (measured 0.35 um), read as threaded through the rings
// where they are.
TEST(FrsDomeKnotExercise, MountedEyeletsCarryTheRestingThread) {
  std::unique_ptr<FrsDomeKnotExercise> ex = create(engine::ShapeMount{150, 1, 0.002});
  ASSERT_TRUE(ex);
  const std::vector<engine::MountedShape>& mounts = ex->world().mounts();
  ASSERT_EQ(mounts.size(), 2u);
  for (const engine::MountedShape& m : mounts) {
    EXPECT_EQ(ex->world().shapes()[m.shape].type, engine::ShapeType::Torus);
    EXPECT_DOUBLE_EQ(m.def.stiffness, 150);
  }
  EXPECT_NE(mounts[0].shape, mounts[1].shape);
  const InstrumentTargets rest = ex->restingTargets();
  for (int i = 0; i < 200; ++i) ex->step(rest);
  ex->finish();
  EXPECT_EQ(ex->progress().phase(), KnotPhase::Threaded);
  for (const engine::MountedShape& m : mounts) {
    const engine::Vec3 moved = ex->world().shapes()[m.shape].pose.position - m.rest;
    EXPECT_LT(moved.norm(), 0.74e-6);
  }
  // The rings face each other across the dome's top (geometry.yaml): their centres 4 mm out along
  // the 90 mm dome's normal from x = -11 and +11 mm, so 2 (11 + 4 * 11 / 90) mm apart, their
  // 0.6 mm wires 1.2 mm less; each moved less than 0.74 um.
  EXPECT_NEAR(ex->outcome().eyeletGap, 2 * 0.011 * (1 + 0.004 / 0.090) - 2 * 0.0006, 2 * 0.74e-6);
}

// The scissors come down over the left tail 4 cm from the dome axis and close: the engine cuts
// it at node 14 (a Cut event; the free 14-segment end is thread 0, the 46 segments through both
// eyelets to the needle thread 1), the metrics count it, and since no knot is tied the state
// machine counts a cut before the knot. The left tail is cut since the right one ends on the
// resting needle: held at both ends there, the closing blades break it.
TEST(FrsDomeKnotExercise, ScissorsCutBeforeTheKnotIsAFault) {
  std::unique_ptr<FrsDomeKnotExercise> ex = create();
  ASSERT_TRUE(ex);
  InstrumentTargets t = ex->restingTargets();
  InstrumentTarget& scissors = target(t, Instrument::Scissors);
  // The blades point down and open across the thread; the thread enters them 4 mm up from the tip.
  scissors.position = engine::Vec3(-0.04, 0, ex->world().threads()[0].nodes()[14].x.z() - 0.004);
  for (int i = 0; i < 300; ++i) ex->step(t);
  scissors.jaw = 0;
  for (int i = 0; i < 200; ++i) ex->step(t);
  ex->finish();
  ASSERT_EQ(ex->world().threads().size(), 2u);
  const Metrics m = ex->metrics();
  EXPECT_EQ(m.cuts[static_cast<int>(Instrument::Scissors)], 1);
  EXPECT_GT(m.pathLength[static_cast<int>(Instrument::Scissors)], 0.03);
  EXPECT_EQ(ex->progress().cutsBeforeTied(), 1);
  EXPECT_EQ(ex->progress().tailCuts(), 0);
  EXPECT_EQ(ex->progress().phase(), KnotPhase::Threaded);
  EXPECT_EQ(m.breakages, 0);
  EXPECT_EQ(ex->suturePiece(), 1);
  EXPECT_EQ(ex->world().threads()[1].segmentCount(), 46);
  EXPECT_EQ(ex->score().cutBeforeTied, 100.0);
}

}  // namespace
}  // namespace exercises
