// The shipped air-knot trajectory (tools/knot_trajectory.py) through the physics, at 240 segments:
// the tightened throw's tuck, hand-over and re-take, then both legs pulled apart and up instead of
// low along the dome, so that the throw closes where it is, above the eyelets, and the recogniser
// must call it an air knot (tightened away from the ring) and the score must count it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/exercises/frs_dome_knot/scripted_session.h"

namespace exercises {
namespace {

// Measured (240 segments, the x86-64-v3 build, targets sampled at the start of each step as the CLI
// run does): the same first 26.45 s as the tightened throw (tightened_throw_test.cpp), so the same
// 0.24 r into a shape at 9.84 s. From the re-take the knot reads 195 r, 4.3 mm from the ring; the
// upward pull lifts it to 14 mm and closes it there: tight (16 r) from 30.10 s, 11.4 mm from the
// ring at the nearest (the air-knot distance is 10 r, 1.26 mm); then, held, it reads 16.2 r from
// 33.45 s to the end, 11.8 mm from the ring, 1.38 turns: still tight, as a tight knot reads loose
// only beyond KnotRules::looseTightness (20); the tension peaks at 10.9 N (rupture 17.4 N). The
// knot has flipped between readings with the engine before: it ended at 14.5 r (1.34 turns) until
// the grasps took the thread as it lies (Grasp), and read 24.0 r from 32.5 s before that, since
// the held stretch was shielded from the dome (both in the measure before 2026-12-25, the knot's
// radius from its centroid, in which this ending read 24.1 r and tight from 32.15 s). So the
// bounds are the measured numbers with room for rounding. About 6 minutes (Release, one core).
TEST(FrsDomeKnotAirKnot, TheThrowPulledUpClosesAboveTheRingAndIsScoredAsAnAirKnot) {
  double nearestTight = 1;  // [m] the nearest to the ring a tight knot was read
  double firstTight = -1, lastLoosened = -1;  // [s]
  bool wasTight = false;
  test::ScriptedSession session;
  test::playScript(
      "assets/trajectories/frs-dome-knot-air-knot.yaml", session,
      [&](double t, const engine::SurgicalKnotReport& knot) {
        const bool tight = !knot.throws.empty() && knot.tightness <= KnotRules{}.maxTightness;
        if (tight) nearestTight = std::min(nearestTight, static_cast<double>(knot.ringDistance));
        if (tight && firstTight < 0) firstTight = t;
        if (wasTight && !tight) lastLoosened = t;
        wasTight = tight;
      },
      240);
  ASSERT_TRUE(session.exercise);
  FrsDomeKnotExercise* ex = session.exercise.get();
  test::expectCleanHandling(session, 2, 1);
  const Metrics m = ex->metrics();
  const ExerciseOutcome o = ex->outcome();
  test::expectPenetrationBelow(session, "air knot", 0.1, 0.25);
  std::printf("air knot: %.3f turns, tightness %.2f r, %.2f mm from the ring (tight at least %.2f mm, first read tight "
              "at %.2f s, last read loose again at %.2f s), air knot %d; tension max %.3f N; score penalty %.0f\n",
              o.throws.empty() ? 0.0 : o.throws[0].turns, o.tightness, o.ringDistance * 1e3, nearestTight * 1e3,
              firstTight, lastLoosened, static_cast<int>(o.airKnot), m.tensionMax, o.score.airKnot);
  test::expectLeftHalfKnot(o, 1.38, 0.02);
  EXPECT_NEAR(firstTight, 30.10, 0.11);
  EXPECT_NEAR(lastLoosened, 33.45, 0.11);
  EXPECT_TRUE(o.tight);
  EXPECT_NEAR(o.tightness, 16.2, 0.5);
  // Tightened away from the ring, and never drawn down to it: every tight reading at least 8 times
  // the air-knot distance (10 r) from it.
  EXPECT_TRUE(o.airKnot);
  EXPECT_NEAR(o.ringDistance, 11.8e-3, 0.5e-3);
  EXPECT_GT(nearestTight, 8 * 10 * session.radius);
  EXPECT_EQ(o.loops, 0);
  EXPECT_NEAR(m.tensionMax, 10.9, 0.3);
  // The progress says so once, when the knot tightened, and never that it was seated.
  const auto count = [&](KnotEventKind kind) {
    return std::count_if(o.events.begin(), o.events.end(), [&](const KnotEvent& e) { return e.kind == kind; });
  };
  EXPECT_EQ(count(KnotEventKind::AirKnot), 1);
  EXPECT_EQ(count(KnotEventKind::Seated), 0);
  EXPECT_EQ(count(KnotEventKind::Tightened), 1);
  // Scored as the config weighs it; the half knot is not the surgeon's knot, so the task is not
  // complete and scores nothing.
  EXPECT_EQ(o.score.airKnot, ex->config().scoring.airKnot);
  EXPECT_GT(o.score.airKnot, 0);
  EXPECT_FALSE(o.complete);
  EXPECT_EQ(o.score.total, 0);
}

}  // namespace
}  // namespace exercises
