// The shipped cut-tails trajectory (tools/knot_trajectory.py) through the physics, at 240
// segments: the tightened throw (assets/trajectories/frs-dome-knot-tightened-throw.yaml, the same
// keys to 36.6 s): the first throw's wraps are tucked (the left jaws turned to point along +x and
// drawn on through them with the tail's end), the end is handed over (the jaws open and back
// out, leaving it through the wraps), the jaws come round and take the tail again, and both legs
// are pulled apart along x until the knot lies tight on the eyelets. Then the scissors cut both
// tails 6 mm from the knot, before the knot is the surgeon's knot the task asks for: two faults.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "tests/exercises/frs_dome_knot/scripted_session.h"

namespace exercises {
namespace {

// Measured (240 segments: at 120 a knot drawn this tight passes through itself, README "Exercises";
// the x86-64-v3 build, the targets sampled at the start of each step as the CLI run does): the tuck
// reads a left double throw of 2.16-2.19 turns from 16.30 to 16.95 s (from 16.25 s before the grasps
// took the thread as it lies); opening the jaws lets the stiff tail spring and the double loses a
// wrap, so from 17.0 s on every reading is one left single throw.
// The jaws take the tail again at 26.1 s and the pull draws the knot down onto the eyelets and
// closes it there: 13.2 r at the end, 0.73 mm from the ring, 1.41 turns, seated, not an air knot;
// the tension peaks at 11.6 N (rupture 17.4 N: pulled 1 mm further each way it breaks). Along the
// way, as measured before the grasps took the thread as it lies (Grasp): 34.1 r at 32.5 s under
// 2.5 N, tight (16 r) from 35.1 s, 8.1 N held at the end. The strands overlap at most 3.7 um (0.03
// r); the thread sinks 29.9 um (0.24 r) into a shape once, at 9.84 s while the tail is wound (into
// the left driver's shaft, within a step split 6 ways; the first throw's spiral at 120 segments
// sinks 0.10 r), and at most 0.08 r after the hand-over: the steps are redone in halves down to
// h/32 and the deepest is kept. The bounds are the measured numbers with room for rounding, not
// for a different knot. The cuts (38.95 and 43.15 s): pieces of 58.75, 23.75 and 67.50 mm; the
// knot piece relaxes a little once its legs are free and the eyelets' springs pull on the bight
// alone (1.34 turns, 12.8 r, 0.91 mm from the ring); the scissors feel 0.011 N at most. About 8
// minutes (Release, one core).
constexpr double kDoubleFrom = 16.30, kDoubleTo = 16.95, kHandedOver = 17.0;  // [s]
constexpr double kTightened = 37.1;  // the tightened throw's end (its script's end and 0.5 s) [s]

TEST(FrsDomeKnotTightenedThrow, TheTuckedThrowHandedOverIsTightenedOnTheEyeletsAndItsTailsCut) {
  int doubleReadings = 0, tuckReadings = 0, laterReadings = 0, laterThrows = 0;
  engine::SurgicalKnotReport tightened;  // the last reading before the scissors move
  test::ScriptedSession session;
  test::playScript(
      "assets/trajectories/frs-dome-knot-cut-tails.yaml", session,
      [&](double t, const engine::SurgicalKnotReport& knot) {
        const bool one = knot.throws.size() == 1 && knot.throws[0].handedness == engine::Handedness::Left;
        if (t >= kDoubleFrom - 1e-9 && t <= kDoubleTo + 1e-9) {
          ++tuckReadings;
          doubleReadings += one && knot.throws[0].isDouble ? 1 : 0;
          if (!(one && knot.throws[0].isDouble)) std::printf("tuck reading at %.2f s: not a double\n", t);
        }
        if (t >= kHandedOver - 1e-9) {
          ++laterReadings;
          laterThrows += one && !knot.throws[0].isDouble ? 1 : 0;
        }
        if (t <= kTightened + 1e-9) tightened = knot;
      },
      240);
  ASSERT_TRUE(session.exercise);
  FrsDomeKnotExercise* ex = session.exercise.get();
  // The left driver takes the tail twice (before the throw and after the hand-over), the right
  // driver the needle once.
  test::expectCleanHandling(session, 2, 1);
  const Metrics m = ex->metrics();
  const ExerciseOutcome o = ex->outcome();
  test::expectPenetrationBelow(session, "tightened throw", 0.1, 0.25);
  std::printf("tightened throw: tuck %d/%d readings double, then %d/%d one single throw; at %.2f s %.3f turns, "
              "tightness %.2f r, %.2f mm from the ring, air knot %d; tension max %.3f N\n",
              doubleReadings, tuckReadings, laterThrows, laterReadings, kTightened,
              tightened.throws.empty() ? 0.0 : tightened.throws[0].turns, tightened.tightness,
              tightened.ringDistance * 1e3, static_cast<int>(tightened.airKnot), m.tensionMax);
  EXPECT_EQ(tuckReadings, 14);
  EXPECT_EQ(doubleReadings, tuckReadings);
  EXPECT_GT(laterReadings, 600);
  EXPECT_EQ(laterThrows, laterReadings);
  // Drawn down onto the eyelets and closed: a half knot through them, tight and seated.
  ASSERT_EQ(tightened.throws.size(), 1u);
  EXPECT_NEAR(tightened.throws[0].turns, 1.41, 0.02);
  EXPECT_NEAR(tightened.tightness, 9.25, 0.5);
  EXPECT_LE(tightened.tightness, KnotRules{}.maxTightness);
  EXPECT_NEAR(tightened.ringDistance, 0.7e-3, 0.2e-3);
  EXPECT_FALSE(tightened.airKnot);
  EXPECT_NEAR(m.tensionMax, 11.6, 0.3);
  EXPECT_EQ(o.loops, 0);

  // The cuts: three pieces whose rest lengths add up to the thread's, the knot on the middle one
  // with its two 6 mm tails; two cuts before the task's knot was tied, each a fault.
  const auto& threads = ex->world().threads();
  ASSERT_EQ(threads.size(), 3u);
  double rest = 0;
  std::vector<double> pieces;
  for (const engine::Thread& t : threads) {
    double l = 0;
    for (int i = 0; i < t.segmentCount(); ++i) l += t.restLength(i);
    pieces.push_back(l);
    rest += l;
  }
  std::printf("cut tails: pieces %.2f, %.2f, %.2f mm; %.2f turns, tightness %.2f r, %.2f mm from the ring; scissors "
              "contact force max %.3f N; score penalty for the cuts %.0f\n",
              pieces[0] * 1e3, pieces[1] * 1e3, pieces[2] * 1e3, o.throws.empty() ? 0.0 : o.throws[0].turns, o.tightness,
              o.ringDistance * 1e3, m.contactForceMax[static_cast<int>(Instrument::Scissors)], o.score.cutBeforeTied);
  EXPECT_NEAR(rest, ex->config().threadLength, 1e-12 * rest);
  EXPECT_EQ(o.cutsBeforeTied, 2);
  EXPECT_EQ(o.tailCuts, 0);
  EXPECT_EQ(m.cuts[static_cast<int>(Instrument::Scissors)], 2);
  EXPECT_EQ(std::count_if(o.events.begin(), o.events.end(),
                          [](const KnotEvent& e) { return e.kind == KnotEventKind::CutBeforeTied; }),
            2);
  EXPECT_DOUBLE_EQ(o.score.cutBeforeTied, 2 * ex->config().scoring.cutBeforeTied);
  EXPECT_NEAR(pieces[1], 23.75e-3, 1e-9);
  // The knot stays on the eyelets, tight.
  test::expectLeftHalfKnot(o, 1.34, 0.02);
  EXPECT_NEAR(o.tightness, 9.09, 0.5);
  EXPECT_NEAR(o.ringDistance, 0.94e-3, 0.2e-3);
  EXPECT_TRUE(o.tight);
  EXPECT_FALSE(o.airKnot);
  EXPECT_LT(m.contactForceMax[static_cast<int>(Instrument::Scissors)], ex->config().cues.instrumentForceWarning);
}

}  // namespace
}  // namespace exercises
