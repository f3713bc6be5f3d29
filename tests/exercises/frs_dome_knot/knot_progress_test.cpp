#include "exercises/frs_dome_knot/knot_progress.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/topology/knot_curves.h"
#include "exercises/frs_dome_knot/knot_observer.h"

namespace exercises {
namespace {

using engine::SurgicalKnotClass;
using engine::Vec3;

// Constructed threads through a ring (engine/topology/knot_curves.h). The ring is the knot ring
// and both eyelets (the bight passes through it once), or eyelet 1 is moved 10 cm away along its
// axis (the suture is not through it). A second eyelet beside the ring is no good here: a tight
// knot sits 0.3 mm above the ring, inside any wider or shifted circle's disk.
struct KnotScene {
  engine::SurgicalKnotCurves curves;
  KnotRings rings;
};

KnotScene setup(const engine::SurgicalKnotDef& def, bool secondEyeletThreaded = true) {
  KnotScene s;
  s.curves = engine::surgicalKnot(def);
  const Vec3 center(0, 0, -def.postHeight - def.ringRadius);
  s.rings.eyelets[0] = s.curves.ring;
  s.rings.knotRing = s.curves.ring;
  s.rings.eyelets[1] = secondEyeletThreaded ? s.curves.ring
                                             : circlePolyline(center + Vec3(0.1, 0, 0), Vec3::UnitX(), def.ringRadius, 48);
  return s;
}

// A knot tied tight on the ring: strands touching (wrap radius = the 0.125 mm thread radius),
// 1 mm pitch, throws 0.3 mm apart, 0.3 mm above the ring.
engine::SurgicalKnotDef tightKnot(std::vector<engine::ThrowDef> throws) {
  engine::SurgicalKnotDef d;
  d.throws = std::move(throws);
  d.wrapRadius = 1.25e-4;
  d.pitch = 1.0e-3;
  d.throwGap = 0.3e-3;
  d.postHeight = 0.3e-3;
  return d;
}

const std::vector<engine::ThrowDef> kSurgeons = {{2, true}, {1, false}, {1, true}};

KnotObservation observe(const KnotScene& s, double time, int cuts = 0) {
  const SutureView v = observeSuture({s.curves.thread}, s.rings, engine::SurgicalKnotOptions{});
  KnotObservation o;
  o.time = time;
  o.eyeletLinking = v.eyeletLinking;
  o.knot = v.knot;
  o.cuts = cuts;
  return o;
}

// The straight suture through both rings before any throw: along x through the ring's centre.
KnotObservation straightThrough(const KnotScene& s, double time) {
  KnotObservation o;
  o.time = time;
  std::vector<Vec3> line;
  const Vec3 c = 0.5 * (s.curves.ring[0] + s.curves.ring[s.curves.ring.size() / 2]);
  for (int i = 0; i <= 60; ++i) line.push_back(c + Vec3(-0.075 + 0.0025 * i, 0, 0));
  const SutureView v = observeSuture({line}, s.rings, engine::SurgicalKnotOptions{});
  o.eyeletLinking = v.eyeletLinking;
  o.knot = v.knot;
  return o;
}

int count(const std::vector<KnotEvent>& events, KnotEventKind k) {
  int n = 0;
  for (const KnotEvent& e : events) n += e.kind == k ? 1 : 0;
  return n;
}

// The time of the first event of kind `k`, -1 for none [s].
double firstTime(const std::vector<KnotEvent>& events, KnotEventKind k) {
  for (const KnotEvent& e : events)
    if (e.kind == k) return e.time;
  return -1;
}

// The exercise reads the knot every 50 ms (FrsDomeKnotExercise::kObservePeriod); a change of
// throws or class counts once read for throwHoldTime.
constexpr double kPeriod = 0.05;  // [s]
const double kHold = KnotRules{}.throwHoldTime;

// `o` read every kPeriod from `from` to `to` (both included); the events it caused.
std::vector<KnotEvent> hold(KnotProgress& p, KnotObservation o, double from, double to) {
  std::vector<KnotEvent> all;
  for (int i = 0; from + kPeriod * i <= to + 1e-9; ++i) {
    o.time = from + kPeriod * i;
    for (const KnotEvent& e : p.update(o)) all.push_back(e);
  }
  return all;
}

// Measured on these curves (Release): the tight surgeon's knot 6.57 thread radii about its axis
// (knot radius 0.82 mm) 0.36 mm from the ring; the loose one (knot_curves defaults: 0.25 mm wrap
// radius, 1.5 mm pitch, 2 mm between throws) 26.1; the same tight knot 6 mm above the ring 6.01 mm
// from it.
TEST(KnotProgress, SurgeonsKnotSeatedThenBothTailsCutCompletes) {
  const KnotScene s = setup(tightKnot(kSurgeons));
  KnotProgress p;
  EXPECT_EQ(p.phase(), KnotPhase::Threading);

  // Threading counts at once.
  std::vector<KnotEvent> e = p.update(straightThrough(s, 1.0));
  EXPECT_EQ(p.phase(), KnotPhase::Threaded);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, KnotEventKind::Threaded);

  const KnotObservation tied = observe(s, 2.0);
  EXPECT_EQ(std::abs(tied.eyeletLinking[0]), 1);
  EXPECT_NEAR(tied.knot.tightness, 6.57, 0.05);
  EXPECT_LT(tied.knot.ringDistance, 0.5e-3);
  // Read, not yet held: nothing changes but the reading.
  EXPECT_TRUE(hold(p, tied, 2.0, 2.0 + kHold - kPeriod).empty());
  EXPECT_EQ(p.phase(), KnotPhase::Threaded);
  EXPECT_EQ(p.lastReading().knotClass, SurgicalKnotClass::Surgeons);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::None);
  e = hold(p, tied, 2.0 + kHold, 2.0 + kHold);
  EXPECT_EQ(p.phase(), KnotPhase::Tied);
  EXPECT_EQ(count(e, KnotEventKind::ThrowTied), 3);
  EXPECT_EQ(count(e, KnotEventKind::KnotClass), 1);
  EXPECT_EQ(count(e, KnotEventKind::Tightened), 1);
  EXPECT_EQ(count(e, KnotEventKind::Seated), 1);
  EXPECT_EQ(count(e, KnotEventKind::AirKnot), 0);
  ASSERT_FALSE(e.empty());
  EXPECT_NE(e[0].detail.find("double right-handed"), std::string::npos) << e[0].detail;
  EXPECT_NE(e[0].detail.find("read since 2.00 s"), std::string::npos) << e[0].detail;
  EXPECT_FALSE(p.airKnot());
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::Surgeons);

  // Cuts count at once.
  e = p.update(observe(s, 3.0, 1));
  EXPECT_EQ(p.phase(), KnotPhase::Tied);
  EXPECT_EQ(count(e, KnotEventKind::TailCut), 1);
  e = p.update(observe(s, 4.0, 2));
  EXPECT_EQ(p.phase(), KnotPhase::Complete);
  EXPECT_EQ(count(e, KnotEventKind::Completed), 1);
  EXPECT_DOUBLE_EQ(p.completionTime(), 4.0);
  EXPECT_EQ(p.tailCuts(), 2);
  EXPECT_EQ(p.cutsBeforeTied(), 0);
  // Complete is final: a later observation changes nothing.
  EXPECT_TRUE(p.update(observe(s, 5.0, 3)).empty());
}

// The same throws drawn loose are a surgeon's knot but not tight: not tied, so a cut is a fault.
TEST(KnotProgress, LooseKnotIsNotTiedAndACutIsAFault) {
  engine::SurgicalKnotDef loose;
  loose.throws = kSurgeons;
  const KnotScene s = setup(loose);
  KnotProgress p;
  const KnotObservation o = observe(s, 1.0);
  EXPECT_EQ(o.knot.knotClass, SurgicalKnotClass::Surgeons);
  EXPECT_NEAR(o.knot.tightness, 26.1, 0.05);
  hold(p, o, 1.0, 2.0);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::Surgeons);
  EXPECT_EQ(p.phase(), KnotPhase::Throwing);
  EXPECT_FALSE(p.tight());
  const std::vector<KnotEvent> e = p.update(observe(s, 2.05, 1));
  EXPECT_EQ(count(e, KnotEventKind::CutBeforeTied), 1);
  EXPECT_EQ(p.cutsBeforeTied(), 1);
  EXPECT_EQ(p.tailCuts(), 0);
}

// Two throws of one hand in a row make a granny knot, which is never the required knot.
TEST(KnotProgress, GrannyKnotIsNeverTied) {
  const KnotScene s = setup(tightKnot({{2, true}, {1, true}, {1, true}}));
  KnotProgress p;
  hold(p, observe(s, 1.0), 1.0, 2.0);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::Granny);
  EXPECT_TRUE(p.tight());
  EXPECT_EQ(p.phase(), KnotPhase::Throwing);
  p.update(observe(s, 2.05, 2));
  EXPECT_EQ(p.phase(), KnotPhase::Throwing);
  EXPECT_EQ(p.cutsBeforeTied(), 2);
}

// Tightened 6 mm above the ring (the analyser's air-knot distance is 10 thread radii, 1.25 mm).
TEST(KnotProgress, KnotTightenedAwayFromTheRingIsAnAirKnot) {
  engine::SurgicalKnotDef d = tightKnot(kSurgeons);
  d.postHeight = 6e-3;
  const KnotScene s = setup(d);
  KnotProgress p;
  const KnotObservation o = observe(s, 1.0);
  EXPECT_NEAR(o.knot.ringDistance, 6.0e-3, 0.1e-3);
  const std::vector<KnotEvent> e = hold(p, o, 1.0, 2.0);
  EXPECT_EQ(count(e, KnotEventKind::AirKnot), 1);
  EXPECT_EQ(count(e, KnotEventKind::Seated), 0);
  EXPECT_TRUE(p.airKnot());
  // Still the right knot, tight: it can be completed, with the air knot's penalty in the score.
  EXPECT_EQ(p.phase(), KnotPhase::Tied);
}

// A tight surgeon's knot read from 1 to 2 s, tight and seated by then.
KnotObservation readTight(KnotProgress& p) {
  const KnotScene s = setup(tightKnot(kSurgeons));
  const KnotObservation o = observe(s, 1.0);
  hold(p, o, 1.0, 2.0);
  return o;
}

// A tightened knot whose readings hover about the limit (16) tightens once; it is loose again
// only beyond KnotRules::looseTightness (20), read for the hold time (0.5 s) on end, and
// tightens again below 16.
TEST(KnotProgress, TightnessHoveringAtTheLimitTightensOnce) {
  KnotProgress p;
  KnotObservation o = readTight(p);
  ASSERT_TRUE(p.tight());
  double t = 2.0;
  for (const double tightness : {15.8, 16.4, 15.9, 17.5, 19.9, 15.3}) {
    o.knot.tightness = tightness;
    hold(p, o, t + kPeriod, t + 0.5);
    t += 0.5;
    EXPECT_TRUE(p.tight()) << tightness;
  }
  EXPECT_EQ(count(p.events(), KnotEventKind::Tightened), 1);
  EXPECT_EQ(count(p.events(), KnotEventKind::Seated), 1);
  o.knot.tightness = 20.1;
  hold(p, o, t + kPeriod, t + 0.5);
  EXPECT_TRUE(p.tight());  // read loose for 0.45 s
  hold(p, o, t + 0.55, t + 0.55);
  EXPECT_FALSE(p.tight());
  EXPECT_EQ(p.phase(), KnotPhase::Throwing);
  o.knot.tightness = 16.5;
  hold(p, o, t + 0.6, t + 1.0);
  EXPECT_FALSE(p.tight());
  o.knot.tightness = 15.0;
  EXPECT_EQ(count(hold(p, o, t + 1.05, t + 1.5), KnotEventKind::Tightened), 1);
  EXPECT_TRUE(p.tight());
}

// The tightness of a closed throw jumps as the crossings that bound it come and go (14.2 to
// 24.0 r and back with nothing moving, in a probe of the instrument tie): a tight knot read loose
// for less than the hold time, again and again, stays tight and tightens once.
TEST(KnotProgress, TightKnotReadLooseForMomentsStaysTight) {
  KnotProgress p;
  KnotObservation o = readTight(p);
  ASSERT_TRUE(p.tight());
  double t = 2.0;
  for (int k = 0; k < 5; ++k) {
    o.knot.tightness = 24.0;
    hold(p, o, t + kPeriod, t + 0.45);  // 9 readings, 0.4 s
    EXPECT_TRUE(p.tight()) << k;
    o.knot.tightness = 14.2;
    hold(p, o, t + 0.5, t + 0.6);
    t += 0.6;
  }
  EXPECT_EQ(count(p.events(), KnotEventKind::Tightened), 1);
  EXPECT_EQ(p.phase(), KnotPhase::Tied);
}

// A curl that stays is a loop once it has been read for a second (KnotRules::loopHoldTime).
TEST(KnotProgress, CurlInATailIsAnAccidentalLoop) {
  engine::SurgicalKnotDef d = tightKnot(kSurgeons);
  d.loopRadius = 3e-3;
  const KnotScene s = setup(d);
  KnotProgress p;
  const std::vector<KnotEvent> e = hold(p, observe(s, 1.0), 1.0, 3.0);
  ASSERT_EQ(count(e, KnotEventKind::LoopFormed), 1);  // the same loop, once
  EXPECT_NEAR(firstTime(e, KnotEventKind::LoopFormed), 2.0, 1e-9);
  EXPECT_EQ(p.loopsFormed(), 1);
  // The loop is outside the throws: the knot itself is still read right.
  EXPECT_EQ(p.phase(), KnotPhase::Tied);
}

// A curl read for less than a second on end, twice (as the wraps of a forming throw read when a
// reading misses the throw), is no loop.
TEST(KnotProgress, ACurlReadForAMomentIsNoLoop) {
  engine::SurgicalKnotDef d = tightKnot(kSurgeons);
  const KnotScene plain = setup(d);
  d.loopRadius = 3e-3;
  const KnotScene curl = setup(d);
  KnotProgress p;
  int loops = 0;
  loops += count(hold(p, observe(curl, 1.0), 1.0, 1.95), KnotEventKind::LoopFormed);
  loops += count(p.update(observe(plain, 2.0)), KnotEventKind::LoopFormed);
  loops += count(hold(p, observe(curl, 2.05), 2.05, 3.0), KnotEventKind::LoopFormed);
  loops += count(p.update(observe(plain, 3.05)), KnotEventKind::LoopFormed);
  EXPECT_EQ(loops, 0);
  EXPECT_EQ(p.loopsFormed(), 0);
}

// Through one eyelet only: threading, whatever the knot.
TEST(KnotProgress, SutureOutOfAnEyeletIsNotThreaded) {
  const KnotScene s = setup(tightKnot(kSurgeons), false);
  KnotProgress p;
  const KnotObservation o = observe(s, 1.0);
  EXPECT_EQ(std::abs(o.eyeletLinking[0]), 1);
  EXPECT_EQ(o.eyeletLinking[1], 0);
  hold(p, o, 1.0, 2.0);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::Surgeons);
  EXPECT_EQ(p.phase(), KnotPhase::Threading);
  EXPECT_FALSE(p.threaded());
}

TEST(KnotProgress, TimeLimitEndsAnUnfinishedTask) {
  const KnotScene s = setup(tightKnot(kSurgeons));
  KnotRules rules;
  rules.timeLimit = 10;
  KnotProgress p(rules);
  hold(p, observe(s, 9.0), 9.0, 9.95);
  EXPECT_EQ(p.phase(), KnotPhase::Tied);
  const std::vector<KnotEvent> e = p.update(observe(s, 10.0));
  EXPECT_EQ(p.phase(), KnotPhase::TimedOut);
  EXPECT_EQ(count(e, KnotEventKind::TimedOut), 1);
  EXPECT_TRUE(p.update(observe(s, 10.05, 2)).empty());
  EXPECT_FALSE(p.complete());
}

// A rupture counts at once, on its first reading, and once.
TEST(KnotProgress, RuptureIsReportedOnce) {
  const KnotScene s = setup(tightKnot(kSurgeons));
  KnotProgress p;
  KnotObservation o = observe(s, 1.0);
  o.ruptures = 1;
  EXPECT_EQ(count(p.update(o), KnotEventKind::ThreadBroken), 1);
  o.time = 1.05;
  EXPECT_EQ(count(p.update(o), KnotEventKind::ThreadBroken), 0);
  EXPECT_EQ(p.ruptures(), 1);
}

// A single throw (a half knot, tight, so the reading is clean) through the ring.
KnotScene halfKnot() { return setup(tightKnot({{1, false}})); }

TEST(KnotProgress, AThrowReadForLessThanTheHoldTimeIsNotTied) {
  const KnotScene s = halfKnot();
  const KnotObservation none = straightThrough(s, 0), half = observe(s, 0);
  ASSERT_EQ(half.knot.throws.size(), 1u);
  ASSERT_TRUE(none.knot.throws.empty());
  KnotProgress p;
  p.update(straightThrough(s, 1.0));
  hold(p, half, 1.05, 1.05 + kHold - kPeriod);
  EXPECT_EQ(p.lastReading().throws.size(), 1u);
  const std::vector<KnotEvent> e = hold(p, none, 1.05 + kHold, 2.0);
  EXPECT_EQ(count(e, KnotEventKind::ThrowTied), 0);
  EXPECT_EQ(count(e, KnotEventKind::KnotClass), 0);
  EXPECT_EQ(p.phase(), KnotPhase::Threaded);
  EXPECT_EQ(p.events().size(), 1u);  // threaded
}

// Read, missed, read, ... every 50 ms, as the shipped first throw's wraps slide, then held: one
// throw tied, when it has been held for the hold time, and never undone.
TEST(KnotProgress, AFlickeringThrowIsTiedOnce) {
  const KnotScene s = halfKnot();
  const KnotObservation none = straightThrough(s, 0), half = observe(s, 0);
  KnotProgress p;
  p.update(straightThrough(s, 1.0));
  for (int i = 1; i <= 20; ++i) {
    KnotObservation o = i % 2 == 1 ? half : none;
    o.time = 1.0 + kPeriod * i;
    p.update(o);
  }
  EXPECT_EQ(p.phase(), KnotPhase::Threaded);
  hold(p, half, 2.05, 3.0);
  EXPECT_EQ(count(p.events(), KnotEventKind::ThrowTied), 1);
  EXPECT_EQ(count(p.events(), KnotEventKind::ThrowUndone), 0);
  EXPECT_EQ(count(p.events(), KnotEventKind::KnotClass), 1);
  EXPECT_NEAR(firstTime(p.events(), KnotEventKind::ThrowTied), 2.05 + kHold, 1e-9);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::HalfKnot);
  EXPECT_EQ(p.phase(), KnotPhase::Throwing);
}

// A throw held, then missed for less than the hold time: not undone; missed for the hold time, it is.
TEST(KnotProgress, AThrowMissedBrieflyIsNotUndone) {
  const KnotScene s = halfKnot();
  const KnotObservation none = straightThrough(s, 0), half = observe(s, 0);
  KnotProgress p;
  p.update(straightThrough(s, 1.0));
  hold(p, half, 1.05, 2.0);
  ASSERT_EQ(count(p.events(), KnotEventKind::ThrowTied), 1);
  std::vector<KnotEvent> e = hold(p, none, 2.05, 2.05 + kHold - kPeriod);
  EXPECT_EQ(p.lastReading().throws.size(), 0u);
  EXPECT_EQ(p.acceptedKnot().throws.size(), 1u);
  for (const KnotEvent& ev : hold(p, half, 2.05 + kHold, 3.0)) e.push_back(ev);
  EXPECT_TRUE(e.empty());
  EXPECT_EQ(p.phase(), KnotPhase::Throwing);

  e = hold(p, none, 3.05, 3.05 + kHold);
  EXPECT_EQ(count(e, KnotEventKind::ThrowUndone), 1);
  EXPECT_EQ(p.phase(), KnotPhase::Threaded);
}

// A square knot of three throws pulled flat reads as a granny of two for seconds while its thread
// still ties the same three trefoils (README, "Not done yet"; engine test
// SurgicalKnot.FlattenedSquareKnotReadsFewerThrowsThanItTies): such a reading, of a knot whose
// topology has not changed, undoes nothing and counts its missed wraps as no loops, however long it
// lasts; the same reading with the thread's knot changed too (a throw really gone) is accepted.
TEST(KnotProgress, AReadingThatContradictsTheThreadsKnotUndoesNothing) {
  const KnotScene s = setup(tightKnot({{1, false}, {1, true}, {1, false}}));
  const KnotObservation square = observe(s, 0);
  ASSERT_EQ(square.knot.knotClass, SurgicalKnotClass::Square);
  ASSERT_TRUE(engine::throwsMatchTopology(square.knot));
  // The middle throw missed: left, left, in a thread that still ties left, right, left.
  KnotObservation misread = square;
  misread.knot.throws.erase(misread.knot.throws.begin() + 1);
  misread.knot.knotClass = SurgicalKnotClass::Granny;
  ASSERT_FALSE(engine::throwsMatchTopology(misread.knot));
  misread.knot.loops.resize(2);
  misread.knot.tightness = 30;
  KnotProgress p;
  p.update(straightThrough(s, 1.0));
  hold(p, square, 1.05, 2.0);
  ASSERT_EQ(count(p.events(), KnotEventKind::ThrowTied), 3);
  ASSERT_TRUE(p.tight());
  EXPECT_TRUE(hold(p, misread, 2.05, 5.0).empty());
  EXPECT_EQ(p.lastReading().throws.size(), 2u);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::Square);
  EXPECT_EQ(p.acceptedKnot().throws.size(), 3u);
  EXPECT_EQ(p.acceptedKnot().tightness, square.knot.tightness);
  EXPECT_TRUE(p.tight());
  EXPECT_EQ(p.loopsFormed(), 0);

  KnotObservation untied = misread;
  untied.knot.topology.determinant = 9;
  untied.knot.topology.signature = 4;
  ASSERT_TRUE(engine::throwsMatchTopology(untied.knot));
  const std::vector<KnotEvent> e = hold(p, untied, 5.05, 5.05 + kHold);
  EXPECT_EQ(count(e, KnotEventKind::ThrowUndone), 1);
  EXPECT_EQ(count(e, KnotEventKind::KnotClass), 1);
  EXPECT_EQ(p.acceptedKnot().knotClass, SurgicalKnotClass::Granny);
}

}  // namespace
}  // namespace exercises
