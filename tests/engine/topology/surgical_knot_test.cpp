#include "engine/topology/surgical_knot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/thread/initial_shape.h"
#include "engine/thread/thread.h"
#include "engine/topology/knot_curves.h"
#include "engine/topology/thread_curve.h"
#include "tests/engine/topology/topology_fixtures.h"

namespace engine {
namespace {

constexpr Real kNoise = 2e-5;  // [m], a sixth of the thread radius

struct Turned {
  std::vector<Vec3> thread, ring;
};

// The generated knot turned and moved at random, its points shaken by noise (below the sample
// spacing: noise larger than that ties the polyline into knots of its own).
Turned turned(const SurgicalKnotCurves& c, std::mt19937& rng, Real noise = kNoise) {
  const Quat q = test::randomRotation(rng);
  const Vec3 shift(0.01, -0.02, 0.03);
  return {test::transformed(c.thread, q, shift, noise, rng), test::transformed(c.ring, q, shift, 0, rng)};
}

SurgicalKnotDef knot(std::vector<ThrowDef> throws) {
  SurgicalKnotDef d;
  d.throws = std::move(throws);
  return d;
}

// Off its ring the throws are overhand knots in a row (tangles 3 and 5 closed: T(2, 3) and T(2, 5)),
// a connected sum: the determinant multiplies (3, 5) and the signature adds (-2, -4 right-handed).
std::pair<std::int64_t, int> expectedTopology(const std::vector<ThrowDef>& throws) {
  std::int64_t det = 1;
  int sig = 0;
  for (const ThrowDef& t : throws) {
    det *= t.turns == 2 ? 5 : 3;
    sig += (t.turns == 2 ? 4 : 2) * (t.rightHanded ? -1 : 1);
  }
  return {det, sig};
}

// Analyses the knot in several poses, with and without its ring, and checks the throws and class.
void expectThrows(const SurgicalKnotDef& def, SurgicalKnotClass cls, unsigned seed, Real noise = kNoise) {
  std::mt19937 rng(seed);
  const SurgicalKnotCurves c = surgicalKnot(def);
  const std::vector<ThrowDef>& expected = def.throws;
  for (int trial = 0; trial < 4; ++trial) {
    const Turned t = turned(c, rng, noise);
    for (const bool withRing : {true, false}) {
      const SurgicalKnotReport r = analyzeSurgicalKnot(t.thread, withRing ? t.ring : std::vector<Vec3>{});
      SCOPED_TRACE(testing::Message() << "trial " << trial << (withRing ? " with ring" : " without ring"));
      EXPECT_EQ(r.knotClass, cls) << surgicalKnotClassName(r.knotClass);
      ASSERT_EQ(r.throws.size(), expected.size());
      for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_EQ(r.throws[k].handedness, expected[k].rightHanded ? Handedness::Right : Handedness::Left) << "throw " << k;
        EXPECT_EQ(r.throws[k].isDouble, expected[k].turns == 2) << "throw " << k;
        EXPECT_NEAR(r.throws[k].turns, expected[k].turns + 0.5, 0.3) << "throw " << k;
      }
      EXPECT_TRUE(r.loops.empty());
      EXPECT_EQ(r.strayCrossings, 0);
      EXPECT_EQ(std::abs(r.ringLinkingNumber), withRing ? 1 : 0);
      EXPECT_FALSE(r.airKnot);
      const auto [det, sig] = expectedTopology(expected);
      EXPECT_EQ(r.topology.determinant, det);
      EXPECT_EQ(r.topology.signature, sig);
      EXPECT_EQ(throwInvariants(r.throws).determinant, det);
      EXPECT_EQ(throwInvariants(r.throws).signature, sig);
      EXPECT_TRUE(throwsMatchTopology(r));
    }
  }
}

TEST(SurgicalKnot, HalfKnotsOfEachHand) {
  expectThrows(knot({{1, true}}), SurgicalKnotClass::HalfKnot, 1);
  expectThrows(knot({{1, false}}), SurgicalKnotClass::HalfKnot, 2);
}

TEST(SurgicalKnot, DoubleThrow) {
  expectThrows(knot({{2, false}}), SurgicalKnotClass::DoubleThrow, 3);
}

TEST(SurgicalKnot, SquareAgainstGranny) {
  expectThrows(knot({{1, true}, {1, false}}), SurgicalKnotClass::Square, 4);
  expectThrows(knot({{1, false}, {1, false}}), SurgicalKnotClass::Granny, 5);
  // Three alternating throws still make a square knot; a repeated hand anywhere makes a granny.
  expectThrows(knot({{1, true}, {1, false}, {1, true}}), SurgicalKnotClass::Square, 6);
  expectThrows(knot({{1, true}, {1, false}, {1, false}}), SurgicalKnotClass::Granny, 7);
}

TEST(SurgicalKnot, SurgeonsKnot) {
  expectThrows(knot({{2, true}, {1, false}}), SurgicalKnotClass::Surgeons, 8);
  expectThrows(knot({{2, false}, {1, true}, {1, false}}), SurgicalKnotClass::Surgeons, 9);
}

// Throws pulled tight and stacked close: wraps 0.32 mm across a 0.25 mm thread, 1 mm pitch, 0.3 mm
// between throws.
TEST(SurgicalKnot, TightlyStackedThrows) {
  const auto tight = [](std::vector<ThrowDef> throws) {
    SurgicalKnotDef d = knot(std::move(throws));
    d.wrapRadius = 1.6e-4;
    d.pitch = 1.0e-3;
    d.throwGap = 0.3e-3;
    return d;
  };
  expectThrows(tight({{1, true}, {1, false}}), SurgicalKnotClass::Square, 11, 0.5 * kNoise);
  expectThrows(tight({{1, true}, {1, true}}), SurgicalKnotClass::Granny, 12, 0.5 * kNoise);
  expectThrows(tight({{2, false}, {1, true}, {1, false}}), SurgicalKnotClass::Surgeons, 13, 0.5 * kNoise);
}

// The polyline at an even spacing of 0.5 mm (about four points per turn of the wrap, as a thread's
// nodes with a few Bezier samples between them give): the same throws.
TEST(SurgicalKnot, CoarselySampledThread) {
  const auto resample = [](const std::vector<Vec3>& p, Real step) {
    std::vector<Vec3> out{p.front()};
    Real carry = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const Real l = (p[i] - p[i - 1]).norm();
      Real t = step - carry;
      for (; t <= l; t += step) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * (t / l));
      carry = l - (t - step);
    }
    out.push_back(p.back());
    return out;
  };
  std::mt19937 rng(14);
  for (const std::vector<ThrowDef>& throws : {std::vector<ThrowDef>{{1, true}, {1, false}}, std::vector<ThrowDef>{{2, false}, {1, true}}}) {
    const SurgicalKnotCurves c = surgicalKnot(knot(throws));
    SurgicalKnotCurves coarse{resample(c.thread, 5e-4), c.ring};
    for (int trial = 0; trial < 4; ++trial) {
      const Turned t = turned(coarse, rng, 0);
      const SurgicalKnotReport r = analyzeSurgicalKnot(t.thread, t.ring);
      ASSERT_EQ(r.throws.size(), throws.size());
      for (std::size_t k = 0; k < throws.size(); ++k) {
        EXPECT_EQ(r.throws[k].handedness, throws[k].rightHanded ? Handedness::Right : Handedness::Left);
        EXPECT_EQ(r.throws[k].isDouble, throws[k].turns == 2);
      }
      EXPECT_TRUE(r.loops.empty());
    }
  }
}

// A curl in a tail is a loop, found whichever view the diagram takes, and does not disturb the
// throws.
TEST(SurgicalKnot, AccidentalLoop) {
  SurgicalKnotDef def = knot({{1, true}, {1, false}});
  def.loopRadius = 2e-3;
  const SurgicalKnotCurves c = surgicalKnot(def);
  std::mt19937 rng(10);
  for (int trial = 0; trial < 4; ++trial) {
    const Turned t = turned(c, rng);
    const SurgicalKnotReport r = analyzeSurgicalKnot(t.thread, t.ring);
    EXPECT_EQ(r.knotClass, SurgicalKnotClass::Square);
    ASSERT_EQ(r.loops.size(), 1u);
    EXPECT_GT(std::abs(r.loops[0].writhe), 0.6);
    // The curl sits half way along a tail, well away from the knot, and is about a loop long.
    EXPECT_GT((r.loops[0].center - r.knotCenter).norm(), 0.3 * def.tail);
    EXPECT_GT(r.loops[0].end - r.loops[0].begin, def.loopRadius);
  }
}

TEST(SurgicalKnot, AirKnotAndRingPassage) {
  SurgicalKnotDef def = knot({{1, true}, {1, false}});
  const SurgicalKnotCurves seated = surgicalKnot(def);
  const SurgicalKnotReport a = analyzeSurgicalKnot(seated.thread, seated.ring);
  EXPECT_FALSE(a.airKnot);
  EXPECT_LT(a.ringDistance, 2 * def.postHeight);
  def.postHeight = 1e-2;
  const SurgicalKnotCurves high = surgicalKnot(def);
  const SurgicalKnotReport b = analyzeSurgicalKnot(high.thread, high.ring);
  EXPECT_TRUE(b.airKnot);
  EXPECT_EQ(b.knotClass, SurgicalKnotClass::Square);
  EXPECT_GT(b.ringDistance, 0.8 * def.postHeight);
  EXPECT_GT(b.centerRingDistance, b.ringDistance);
  // The same knot beside a ring it does not pass through: unlinked, so no air knot either.
  std::vector<Vec3> away;
  for (const Vec3& x : high.ring) away.push_back(x + Vec3(0.05, 0, 0));
  const SurgicalKnotReport c = analyzeSurgicalKnot(high.thread, away);
  EXPECT_EQ(c.ringLinkingNumber, 0);
  EXPECT_FALSE(c.airKnot);
  EXPECT_EQ(c.knotClass, SurgicalKnotClass::Square);
}

// A knot off the ring but on a seat (as on the eyelets the exercise's ring stands in for between
// them) is no air knot. The seat is the ring moved up by what the knot was lifted, so the knot lies
// on it as the seated knot lies on the ring; one 5 cm aside is no seat.
TEST(SurgicalKnot, KnotOnASeatOffTheRingIsNoAirKnot) {
  SurgicalKnotDef def = knot({{1, true}, {1, false}});
  const SurgicalKnotCurves low = surgicalKnot(def);
  const SurgicalKnotReport seated = analyzeSurgicalKnot(low.thread, low.ring);
  const Real lift = 1e-2 - def.postHeight;
  def.postHeight = 1e-2;
  const SurgicalKnotCurves high = surgicalKnot(def);
  std::vector<Vec3> seat, aside;
  for (const Vec3& x : high.ring) seat.push_back(x + Vec3(0, 0, lift)), aside.push_back(x + Vec3(0.05, 0, 0));
  const SurgicalKnotReport on = analyzeSurgicalKnot(high.thread, high.ring, {}, {aside, seat});
  EXPECT_FALSE(on.airKnot);
  EXPECT_GT(on.ringDistance, 0.8 * def.postHeight);
  std::printf("seated %.4f mm from the ring, lifted %.4f mm from the seat\n", seated.ringDistance * 1e3, on.seatDistance * 1e3);
  EXPECT_NEAR(on.seatDistance, seated.ringDistance, 1e-6);
  const SurgicalKnotReport off = analyzeSurgicalKnot(high.thread, high.ring, {}, {aside});
  EXPECT_TRUE(off.airKnot);
  EXPECT_EQ(off.seatDistance, off.ringDistance);
}

// The generated knot is a usable initial thread shape: its strands keep well clear of each other.
TEST(SurgicalKnot, GeneratedKnotKeepsClearance) {
  SurgicalKnotDef def = knot({{2, true}, {1, false}, {1, true}});
  const SurgicalKnotCurves c = surgicalKnot(def);
  EXPECT_GT(polylineSelfDistance(c.thread, kPi * def.wrapRadius * 1.1), 1.6 * def.wrapRadius);
}

// Tightness: the same throws wrapped closer and steeper give a smaller, shorter knot.
TEST(SurgicalKnot, TightnessFollowsTheWrap) {
  SurgicalKnotDef loose = knot({{1, true}, {1, false}});
  loose.wrapRadius = 4e-4;
  loose.pitch = 2.5e-3;
  SurgicalKnotDef tight = loose;
  tight.wrapRadius = 1.5e-4;
  tight.pitch = 0.8e-3;
  tight.throwGap = 1.2e-3;
  const SurgicalKnotCurves l = surgicalKnot(loose), t = surgicalKnot(tight);
  const SurgicalKnotReport rl = analyzeSurgicalKnot(l.thread, l.ring), rt = analyzeSurgicalKnot(t.thread, t.ring);
  EXPECT_EQ(rl.knotClass, SurgicalKnotClass::Square);
  EXPECT_EQ(rt.knotClass, SurgicalKnotClass::Square);
  EXPECT_LT(rt.tightness, 0.6 * rl.tightness);
  EXPECT_LT(rt.knotArcLength, 0.6 * rl.knotArcLength);
  // The thread inside the throws is at least the helix length of their wraps.
  const Real wrap = std::hypot(2 * kPi * tight.wrapRadius, tight.pitch);
  EXPECT_GT(rt.knotArcLength, 2 * 2 * 0.5 * wrap);
}

// Tightness is measured across the first throw's twist and per turn along it: the same double
// throw (5 half twists, 2.5 turns of the pair) at 1, 2 and 4 mm pitch lies within its wraps'
// radius of its axis and 2.5 pitches along it, each widened by the analysis' quarter turn of
// thread at the twist's ends, where its legs leave it.
TEST(SurgicalKnot, TightnessIsAcrossTheTwistAndPerTurnAlongIt) {
  SurgicalKnotDef def = knot({{2, true}});
  def.wrapRadius = 1.25e-4;
  for (const Real pitch : {1e-3, 2e-3, 4e-3}) {
    def.pitch = pitch;
    const SurgicalKnotCurves c = surgicalKnot(def);
    const SurgicalKnotReport r = analyzeSurgicalKnot(c.thread, c.ring);
    SCOPED_TRACE(testing::Message() << "pitch " << pitch);
    ASSERT_EQ(r.knotClass, SurgicalKnotClass::DoubleThrow);
    std::printf("double at pitch %.0f mm: %.2f turns, radius %.2f r, length %.2f mm, tightness %.2f r\n", pitch * 1e3,
                r.throws[0].turns, r.knotRadius / 1.25e-4, r.knotLength * 1e3, r.tightness);
    EXPECT_GT(std::abs(r.throws[0].axis.x()), 0.99);  // the throws lie along x (knot_curves.h)
    const Real quarterTurn = 0.25 * std::hypot(2 * kPi * def.wrapRadius, pitch);
    EXPECT_GE(r.knotRadius, def.wrapRadius * (1 - 1e-9));
    EXPECT_LE(r.knotRadius, def.wrapRadius + quarterTurn);
    EXPECT_GE(r.knotLength, 2.5 * pitch);
    EXPECT_LE(r.knotLength, 2.5 * pitch + 2 * quarterTurn);
    EXPECT_DOUBLE_EQ(r.tightness, std::max(r.knotRadius, 0.5 * r.knotLength / r.throws[0].turns) / 1.25e-4);
  }
}

// The generated square knot as a thread's initial shape (nodes laid along it by arc length): the
// thread's own centreline, nodes and Bezier samples, still reads as the same knot on its ring.
TEST(SurgicalKnot, GeneratedKnotAsAThreadShape) {
  const SurgicalKnotCurves c = surgicalKnot(knot({{2, true}, {1, false}}));
  ThreadDef def;
  def.centerline = c.thread;
  def.length = polylineLength(c.thread);
  def.segments = 200;
  ASSERT_EQ(validateThreadDef(def), "");
  const Thread thread(def);
  const SurgicalKnotReport r = analyzeSurgicalKnot(threadCenterline(thread, 3), c.ring);
  EXPECT_EQ(r.knotClass, SurgicalKnotClass::Surgeons);
  EXPECT_NE(r.ringLinkingNumber, 0);
  EXPECT_FALSE(r.airKnot);
  EXPECT_TRUE(r.loops.empty());
}

// A simulated thread's centreline (nodes and Bezier samples) through the same analysis: the engine's
// loose overhand knot is a trefoil, and a half knot with nothing in its bight, of the same hand.
TEST(SurgicalKnot, ThreadCenterlineOfAnOverhandKnot) {
  ThreadDef def;
  def.length = 0.1;
  def.segments = 60;
  def.centerline = overhandKnotCenterline(Vec3::Zero(), 0.01, 0.1, 1e-3);
  ASSERT_FALSE(def.centerline.empty());
  ASSERT_EQ(validateThreadDef(def), "");
  const Thread thread(def);
  const std::vector<Vec3> line = threadCenterline(thread, 4);
  EXPECT_EQ(line.size(), 4u * 60 + 1);
  const SurgicalKnotReport r = analyzeSurgicalKnot(line, {});
  EXPECT_EQ(r.topology.determinant, 3);
  ASSERT_EQ(std::abs(r.topology.signature), 2);
  EXPECT_EQ(r.knotClass, SurgicalKnotClass::HalfKnot);
  ASSERT_EQ(r.throws.size(), 1u);
  EXPECT_EQ(r.throws[0].handedness, r.topology.signature < 0 ? Handedness::Right : Handedness::Left);
}

// The nodes of a simulated thread (tests/engine/topology/data: x y z a line, # comments).
std::vector<Vec3> nodesFromFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<Vec3> nodes;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    Vec3 x;
    s >> x.x() >> x.y() >> x.z();
    nodes.push_back(x);
  }
  return nodes;
}

// The stand-in for the tissue between the FRS dome's top eyelets: a circle of their ring radius
// round the line joining them (x), at x.
// A circle of 48 points about `axis` (unit) through `center`.
std::vector<Vec3> circle(const Vec3& center, const Vec3& axis, Real radius) {
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  std::vector<Vec3> c;
  for (int k = 0; k < 48; ++k) c.push_back(center + radius * (std::cos(2 * kPi * k / 48) * u + std::sin(2 * kPi * k / 48) * v));
  return c;
}

std::vector<Vec3> eyeletStandIn(Real x) { return circle(Vec3(x, 0, 0.0933), Vec3::UnitX(), 0.003); }

// A square knot of three throws (left, right, left) pulled until it lies flat, from the simulation
// (README, "Not done yet": the third throw). Half a second apart the thread's own knot is the same,
// three trefoils of signature +2 (the strands never pass through each other), but the middle
// throw's strands, which linked about a turn, then link less than the 0.9 a throw needs, and the
// reading loses it: the report says so instead of passing the granny of two throws off as the
// thread's knot.
// The ring is eyeletStandIn, the nodes' polyline the thread.
TEST(SurgicalKnot, FlattenedSquareKnotReadsFewerThrowsThanItTies) {
  const std::vector<Vec3> ring = eyeletStandIn(0.0);
  const std::string data = "tests/engine/topology/data/third-throw-pulled-";
  const SurgicalKnotReport before = analyzeSurgicalKnot(nodesFromFile(data + "94.0s.txt"), ring);
  const SurgicalKnotReport after = analyzeSurgicalKnot(nodesFromFile(data + "94.5s.txt"), ring);
  for (const SurgicalKnotReport* r : {&before, &after}) {
    EXPECT_EQ(r->topology.determinant, 27);
    EXPECT_EQ(r->topology.signature, 2);
    EXPECT_EQ(std::abs(r->ringLinkingNumber), 1);
  }
  EXPECT_EQ(before.knotClass, SurgicalKnotClass::Square) << surgicalKnotClassName(before.knotClass);
  ASSERT_EQ(before.throws.size(), 3u);
  EXPECT_TRUE(throwsMatchTopology(before));
  EXPECT_EQ(after.knotClass, SurgicalKnotClass::Granny) << surgicalKnotClassName(after.knotClass);
  EXPECT_EQ(after.throws.size(), 2u);
  EXPECT_FALSE(throwsMatchTopology(after));
}

// A double first throw from the simulation, drawn down onto the sprung eyelets and locked there
// (README, "Not done yet": the double locks): 8 mm long across their gap, its wraps on each other.
TEST(SurgicalKnot, LockedDoubleAcrossTheEyeletsReadsTight) {
  const std::vector<Vec3> ring = eyeletStandIn(-0.005);  // midway between the eyelets drawn in
  const SurgicalKnotReport r = analyzeSurgicalKnot(nodesFromFile("tests/engine/topology/data/double-locked-34.4s.txt"), ring);
  ASSERT_EQ(r.knotClass, SurgicalKnotClass::DoubleThrow);
  EXPECT_NEAR(r.throws[0].turns, 2.39, 0.01);
  // Measured (Release): 8.2 mm long along its axis, which runs along the eyelets' line (x), and
  // 7.07 thread radii across it: half its length per turn, 13.7 r, is its tightness (34.2 from
  // its centroid), tight by the exercise's 16.
  EXPECT_GT(std::abs(r.throws[0].axis.x()), 0.99);
  EXPECT_NEAR(r.knotLength, 8.20e-3, 0.01e-3);
  EXPECT_NEAR(r.knotRadius / 1.25e-4, 7.07, 0.02);
  EXPECT_NEAR(r.tightness, 13.73, 0.02);
  EXPECT_EQ(std::abs(r.ringLinkingNumber), 1);
}

// The surgeon's knot's first two throws from the simulation, standing on the sprung eyelets held
// 6.8 mm apart by the locked double (tools/knot_trajectory.py second-throw-let-go at 50 s, the
// eyelets' poses in the file's header). The ring between the eyelets, as the exercise builds it,
// is 1.6 mm from the knot, beyond the 10 thread radii of a seated knot; the knot lies on an
// eyelet's wire: the thread's radius and the wire's, 0.725 mm, from its centreline.
TEST(SurgicalKnot, TwoThrowsOnTheEyeletsAreSeatedOnThem) {
  const Vec3 c0(-0.00354, 0.00007, 0.09403), c1(0.00324, -0.00031, 0.09345);
  const std::vector<std::vector<Vec3>> eyelets{circle(c0, Vec3(0.9925, 0, 0.1222).normalized(), 0.003),
                                               circle(c1, Vec3(0.9925, 0, -0.1222).normalized(), 0.003)};
  const std::vector<Vec3> ring = circle(0.5 * (c0 + c1), (c1 - c0).normalized(), 0.003);
  const std::vector<Vec3> nodes = nodesFromFile("tests/engine/topology/data/surgeons-two-throws-50.0s.txt");
  const SurgicalKnotReport alone = analyzeSurgicalKnot(nodes, ring);
  const SurgicalKnotReport r = analyzeSurgicalKnot(nodes, ring, {}, eyelets);
  std::printf("two throws on the eyelets: %.2f mm from the ring, %.3f mm from an eyelet\n", r.ringDistance * 1e3,
              r.seatDistance * 1e3);
  ASSERT_EQ(r.knotClass, SurgicalKnotClass::Surgeons) << surgicalKnotClassName(r.knotClass);
  EXPECT_EQ(r.topology.determinant, 15);
  EXPECT_EQ(std::abs(r.ringLinkingNumber), 1);
  EXPECT_GT(r.ringDistance, 10 * 1.25e-4);
  EXPECT_TRUE(alone.airKnot);
  EXPECT_FALSE(r.airKnot);
  EXPECT_NEAR(r.seatDistance, 0.725e-3, 0.03e-3);
}

// A half knot from the simulation whose tail end lies along the strand, slack (the air-knot
// trajectory after its hand-over, README "The air knot"): close across its axis (10.3 thread
// radii) but 14 mm long for its 1.23 turns, so loose: 45.6 (the exercise's tight is 16 and less).
TEST(SurgicalKnot, SlackHalfKnotLyingAlongTheStrandReadsLoose) {
  const std::vector<Vec3> ring = eyeletStandIn(0.0);
  const SurgicalKnotReport r = analyzeSurgicalKnot(nodesFromFile("tests/engine/topology/data/half-knot-slack-20.0s.txt"), ring);
  ASSERT_EQ(r.knotClass, SurgicalKnotClass::HalfKnot);
  std::printf("slack half knot: %.2f turns, radius %.2f r, length %.2f mm, tightness %.2f r\n", r.throws[0].turns,
              r.knotRadius / 1.25e-4, r.knotLength * 1e3, r.tightness);
  EXPECT_NEAR(r.throws[0].turns, 1.23, 0.01);
  EXPECT_NEAR(r.knotRadius / 1.25e-4, 10.3, 0.05);
  EXPECT_NEAR(r.tightness, 45.56, 0.02);
}

}  // namespace
}  // namespace engine
