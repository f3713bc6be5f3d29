// The shipped tightened-throw trajectory (tools/knot_trajectory.py) through the physics, at 240
// segments: the first throw's wraps are tucked (the left jaws turned to point along +x and drawn
// on through them with the tail's end), the end is handed over (the jaws open and back out,
// leaving it through the wraps), the jaws come round and take the tail again, and both legs are
// pulled apart along x until the knot lies on the eyelets.

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/exercises/frs_dome_knot/scripted_session.h"

namespace exercises {
namespace {

// Measured (240 segments: at 120 a knot drawn this tight passes through itself, README
// "Exercises"; the x86-64-v3 build, the targets sampled at the start of each step as the CLI run
// does): the tuck reads a left double throw of 2.16-2.19 turns from 16.25 to 16.95 s; opening
// the jaws lets the stiff tail spring and the double loses a wrap, so from 17.0 s on every
// reading is one left single throw. The jaws take the tail again at 26.1 s and the pull draws
// the knot from 56 thread radii (4.3 mm knot radius at 34 r) down onto the eyelets: 34.1 r,
// 1.2 mm from the ring, 1.48 turns, under 1.43 N at the end (2.54 N at most), so not an air knot,
// though not yet tight (16 r). The strands overlap at most 3.7 um (0.03 r); the thread sinks
// 29.8 um (0.24 r) into a shape once, at 9.85 s while the tail is wound (the first throw's
// spiral, which at 120 segments sinks 0.10 r), and at most 0.08 r after the hand-over: the steps
// are redone in halves down to h/32 and the deepest is kept. The bounds are the measured numbers
// with room for rounding, not for a different knot. About 6 minutes (Release, one core).
constexpr double kDoubleFrom = 16.25, kDoubleTo = 16.95, kHandedOver = 17.0;  // [s]

TEST(FrsDomeKnotTightenedThrow, TheTuckedThrowHandedOverIsDrawnDownOntoTheEyelets) {
  int doubleReadings = 0, tuckReadings = 0, laterReadings = 0, laterThrows = 0;
  test::ScriptedSession session;
  test::playScript(
      "assets/trajectories/frs-dome-knot-tightened-throw.yaml", session,
      [&](double t, const engine::SurgicalKnotReport& knot) {
        const bool one = knot.throws.size() == 1 && knot.throws[0].handedness == engine::Handedness::Left;
        if (t >= kDoubleFrom - 1e-9 && t <= kDoubleTo + 1e-9) {
          ++tuckReadings;
          doubleReadings += one && knot.throws[0].isDouble ? 1 : 0;
        }
        if (t >= kHandedOver - 1e-9) {
          ++laterReadings;
          laterThrows += one && !knot.throws[0].isDouble ? 1 : 0;
        }
      },
      240);
  ASSERT_TRUE(session.exercise);
  FrsDomeKnotExercise* ex = session.exercise.get();
  // The left driver takes the tail twice (before the throw and after the hand-over), the right
  // driver the needle once.
  test::expectCleanHandling(session, 2, 1);
  const Metrics m = ex->metrics();
  const ExerciseOutcome o = ex->outcome();
  std::printf("tightened throw: overlaps %.1f um between strands, %.1f um into a shape; tuck %d/%d readings double, "
              "then %d/%d one single throw; %.3f turns, tightness %.2f r, %.2f mm from the ring, air knot %d; "
              "tension max %.3f N\n",
              session.maxThreadPenetration * 1e6, session.maxShapePenetration * 1e6, doubleReadings, tuckReadings,
              laterThrows, laterReadings, o.throws.empty() ? 0.0 : o.throws[0].turns, o.tightness, o.ringDistance * 1e3,
              static_cast<int>(o.airKnot), m.tensionMax);
  EXPECT_LT(session.maxThreadPenetration, 0.1 * session.radius);
  EXPECT_LT(session.maxShapePenetration, 0.25 * session.radius);
  EXPECT_EQ(tuckReadings, 15);
  EXPECT_EQ(doubleReadings, tuckReadings);
  EXPECT_GT(laterReadings, 340);
  EXPECT_EQ(laterThrows, laterReadings);
  // Drawn down onto the eyelets: a half knot through them, seated (not in the air), not tight.
  test::expectLeftHalfKnot(o, 1.48, 0.02);
  EXPECT_NEAR(o.tightness, 34.1, 1.0);
  EXPECT_NEAR(o.ringDistance, 1.2e-3, 0.2e-3);
  EXPECT_FALSE(o.airKnot);
  EXPECT_FALSE(o.tight);
  EXPECT_NEAR(m.tensionMax, 2.54, 0.1);
  EXPECT_EQ(o.loops, 0);
}

}  // namespace
}  // namespace exercises
