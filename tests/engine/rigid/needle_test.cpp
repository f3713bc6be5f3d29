// The rigid curved needle: its capsule chain, the swage attachment, the grasp by a driver, the
// bending load against the wire's elastic limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "engine/collision/triangle_mesh.h"
#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// SH-1 (the defaults): 22 mm half circle, 0.4 mm wire.
NeedleDef sh1() { return NeedleDef{}; }

// The arc upright in the world xz plane, centre at the origin: local x = world x, local y =
// world z, so the swage is at (R, 0, 0), the top at (0, 0, R), the tip at (-R, 0, 0), and the
// thread leaves the swage straight down.
Pose upright() {
  Pose p;
  p.rotation.col(0) = Vec3::UnitX();
  p.rotation.col(1) = Vec3::UnitZ();
  p.rotation.col(2) = -Vec3::UnitY();
  return p;
}

// A driver whose open jaws (0.16 rad, just above the grasp angle) straddle the upright arc at
// angle a, the jaws along world y across the wire, opening in the arc's plane.
InstrumentDef driverAcross(const NeedleDef& def, const Pose& pose, Real a) {
  const Vec3 radial = pose.rotation * Vec3(std::cos(a), std::sin(a), 0);
  return test::driverAt(pose.toWorld(needleArcPoint(def, a)), Vec3::UnitY(), radial, 0.16);
}

// Closes a driver's jaws and steps until the needle is held (two steps at 10 rad/s).
void closeOn(World& world, int driver, int needle) {
  InstrumentPose target = world.instrument(driver).pose;
  target.jaw = 0;
  world.setInstrumentTarget(driver, target);
  for (int s = 0; s < 5 && !world.needle(needle).grasp.active(); ++s) ASSERT_EQ(world.step().nanCount, 0);
  ASSERT_TRUE(world.needle(needle).grasp.active());
}

// A thread along -z from the swage of the upright needle.
ThreadDef hangingThread(const NeedleDef& def, Real length, int segments) {
  ThreadDef d;
  d.material = test::vicryl30();
  d.length = length;
  d.segments = segments;
  d.start = upright().toWorld(needleArcPoint(def, 0));
  d.direction = -Vec3::UnitZ();
  return d;
}

TEST(Needle, BadDefinitionsAreRejected) {
  EXPECT_EQ(validateNeedleDef(sh1()), "");
  auto problem = [](auto change) {
    NeedleDef d = sh1();
    change(d);
    return validateNeedleDef(d);
  };
  EXPECT_EQ(problem([](NeedleDef& d) { d.arcRadius = 0; }), "needle arc radius must be positive");
  EXPECT_EQ(problem([](NeedleDef& d) { d.arcRadius = std::nan(""); }), "needle arc radius must be positive");
  EXPECT_EQ(problem([](NeedleDef& d) { d.wireRadius = -1e-4; }), "needle wire radius must be positive");
  EXPECT_EQ(problem([](NeedleDef& d) { d.wireRadius = 8e-3; }), "needle wire radius must be less than the arc radius");
  EXPECT_EQ(problem([](NeedleDef& d) { d.arcAngle = 0; }), "needle arc angle must lie between 0 and 2 pi");
  EXPECT_EQ(problem([](NeedleDef& d) { d.arcAngle = 7; }), "needle arc angle must lie between 0 and 2 pi");
  EXPECT_EQ(problem([](NeedleDef& d) { d.yieldStrength = 0; }), "needle yield strength must be positive");
  EXPECT_EQ(problem([](NeedleDef& d) { d.friction = -0.1; }), "needle friction must be non-negative");
  EXPECT_EQ(problem([](NeedleDef& d) { d.chordTolerance = 0; }), "needle chord tolerance must lie in (0, 1]");
  EXPECT_EQ(problem([](NeedleDef& d) { d.pose.rotation(0, 0) = 2; }), "needle pose must be finite with a rotation matrix");
  EXPECT_EQ(problem([](NeedleDef& d) { d.pose.rotation = -Mat3::Identity(); }),
            "needle pose must be finite with a rotation matrix");
  World world(WorldDef{});
  EXPECT_EQ(world.checkNeedle(sh1(), -1), "");
  EXPECT_EQ(world.checkNeedle(sh1(), 0), "needle thread 0 does not exist (the world has 0 threads)");
  ThreadDef td;
  td.material = test::vicryl30();
  td.segments = 4;
  world.createThread(td);
  world.addNeedle(sh1(), 0, ThreadEnd::Last);
  EXPECT_EQ(world.checkNeedle(sh1(), 0, ThreadEnd::First), "");
  EXPECT_EQ(world.checkNeedle(sh1(), 0, ThreadEnd::Last), "thread 0's last end is already swaged to needle 0");
  EXPECT_EQ(world.checkNeedle(sh1(), 1), "needle thread 1 does not exist (the world has 1 threads)");
  NeedleDef bad = sh1();
  bad.arcRadius = -1;
  EXPECT_EQ(world.checkNeedle(bad, -1), "needle arc radius must be positive");
}

// The tangent is the derivative of the arc point along the arc, d x / d s = (1 / R) d x / d a
// (central differences, error O(da^2) ~ 1e-12 relative).
TEST(Needle, ArcTangentIsTheArcPointsDerivative) {
  const NeedleDef d = sh1();
  const Real da = 1e-6;
  for (Real a = 0; a <= d.arcAngle; a += 0.1) {
    const Vec3 fd = (needleArcPoint(d, a + da) - needleArcPoint(d, a - da)) / (2 * da * d.arcRadius);
    EXPECT_LT((fd - needleArcTangent(d, a)).norm(), 1e-8) << a;
    EXPECT_NEAR(needleArcTangent(d, a).norm(), 1, 1e-15);
  }
}

// The chords' sagitta stays under the tolerance: every arc point lies within 0.05 r of some
// capsule's axis, and the capsules are the fewest that do so.
TEST(Needle, CapsuleChainFollowsTheArc) {
  const NeedleDef d = sh1();
  const int n = needleCapsuleCount(d);
  EXPECT_EQ(n, 30);  // R (1 - cos(pi / 2n)) <= 0.05 * 0.2 mm: n >= 29.3
  const Real chord = d.arcAngle / n;
  EXPECT_LE(d.arcRadius * (1 - std::cos(0.5 * chord)), d.chordTolerance * d.wireRadius);
  EXPECT_GT(d.arcRadius * (1 - std::cos(0.5 * d.arcAngle / (n - 1))), d.chordTolerance * d.wireRadius);
  const Pose pose = upright();
  const std::vector<Shape> shapes = needleShapes(d, pose, pose, 0);
  ASSERT_EQ(static_cast<int>(shapes.size()), n);
  Real worst = 0;
  for (int i = 0; i <= 1000; ++i) {
    const Vec3 x = pose.toWorld(needleArcPoint(d, d.arcAngle * i / 1000));
    Real nearest = 1;
    for (const Shape& s : shapes) nearest = std::min(nearest, s.closest(x).distance + s.radius);
    worst = std::max(worst, nearest);
  }
  std::printf("needle: %d capsules, arc within %.3e m of their axes (wire radius %.1e m)\n", n, worst, d.wireRadius);
  EXPECT_LE(worst, d.chordTolerance * d.wireRadius * (1 + 1e-9));
  EXPECT_NEAR(needleYieldMoment(d), 1.6e9 * kPi * std::pow(0.4e-3, 3) / 32, 1e-15);
}

// Each capsule's velocity is its rigid motion over the step: a surface point's velocityAt
// equals its displacement over h to first order (the exact chord of a rotation by h w differs
// by |w|^2 h |x - c| / 2; here 2 rad/s over 1 ms: under 1e-6 m/s on these capsules).
TEST(Needle, CapsuleVelocitiesAreTheirRigidMotion) {
  const NeedleDef d = sh1();
  const Pose pose = upright();
  const Real h = 1e-3;
  Pose next = pose;
  next.position += Vec3(1e-4, -2e-4, 3e-4);
  next.rotation = Eigen::AngleAxis<Real>(2 * h, Vec3(1, 2, 3).normalized()).toRotationMatrix() * pose.rotation;
  const std::vector<Shape> now = needleShapes(d, pose, next, h), then = needleShapes(d, next, next, 0);
  for (std::size_t k = 0; k < now.size(); ++k) {
    for (const Real z : {-1.0, 0.0, 1.0}) {
      const Vec3 local(d.wireRadius, 0, z * now[k].halfLength);
      const Vec3 a = now[k].pose.toWorld(local), b = then[k].pose.toWorld(local);
      const Real arm = (a - now[k].pose.position).norm();
      EXPECT_LT((now[k].velocityAt(a) - (b - a) / h).norm(), 0.5 * 4 * h * arm + 1e-12) << k;
    }
    EXPECT_EQ(then[k].velocity, Vec3::Zero());
  }
}

// A pull out of the arc's plane at the swage, the needle held at the top: the moment
// (x_s - x_g) x F = (R, -R, 0) x (0, 0, F) splits into bending R F (normal to the wire) and
// torsion R F (along it), of which only the bending counts.
TEST(Needle, BendingMomentIsTheNormalPartOfTheLoadsMoment) {
  const NeedleDef d = sh1();
  const Real F = 0.3, R = d.arcRadius;
  const std::vector<NeedleLoad> loads = {{0, needleArcPoint(d, 0), Vec3(0, 0, F)}};
  EXPECT_NEAR(needleBendingMoment(d, 0.5 * kPi, true, loads), R * F, 1e-15);
  EXPECT_EQ(needleBendingMoment(d, 0.5 * kPi, false, loads), 0);  // nothing beyond it towards the tip
  // In the plane, along -y at the swage (the thread pulled along its own line): lever arm R.
  const std::vector<NeedleLoad> inPlane = {{0, needleArcPoint(d, 0), Vec3(0, -F, 0)}};
  EXPECT_NEAR(needleBendingMoment(d, 0.5 * kPi, true, inPlane), R * F, 1e-15);
  EXPECT_NEAR(needleMaxBendingMoment(d, 0.5 * kPi, inPlane), R * F, 1e-15);
}

// A driver closes on the needle, carries it 2 cm and turns it 0.3 rad about its jaws: the needle
// moves rigidly with the jaws, and the thread swaged to it follows within the contacts'
// allowance (a tenth of its radius).
TEST(Needle, CarriedNeedleTakesTheThreadAlong) {
  WorldDef w;
  w.gravity.setZero();
  World world(w);
  const NeedleDef def = sh1();
  const ThreadDef td = hangingThread(def, 0.04, 40);
  const int thread = world.createThread(td);
  NeedleDef placed = def;
  placed.pose = upright();
  ASSERT_EQ(world.checkNeedle(placed, thread), "");
  const int needle = world.addNeedle(placed, thread, ThreadEnd::First);
  const int driver = world.addInstrument(driverAcross(def, placed.pose, 0.5 * kPi));
  closeOn(world, driver, needle);
  ASSERT_EQ(world.needleEvents().size(), 1u);
  EXPECT_EQ(world.needleEvents()[0].kind, NeedleEventKind::Grasp);
  EXPECT_NEAR(world.needle(needle).grasp.angle, 0.5 * kPi, 1e-9);
  EXPECT_FALSE(world.instrument(driver).grasp.active());  // the needle, not the thread

  InstrumentPose target = world.instrument(driver).pose;
  target.tip += Vec3(0.02, 0, 0);
  target.orientation = Quat(Eigen::AngleAxis<Real>(0.3, Vec3::UnitY())) * target.orientation;
  world.setInstrumentTarget(driver, target);
  const Pose inJaws = world.needle(needle).grasp.inJaws;
  Real worstSwage = 0, worstRigid = 0;
  for (int s = 0; s < 60; ++s) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    ASSERT_FALSE(r.diverged);
    const NeedleState& n = world.needle(needle);
    const Pose expected = composePoses(instrumentFrame(world.instrument(driver).pose), inJaws);
    worstRigid = std::max({worstRigid, (n.pose.position - expected.position).norm(),
                           (n.pose.rotation - expected.rotation).norm() * def.arcRadius});
    const Vec3 swage = n.pose.toWorld(needleArcPoint(def, 0));
    const Real off = (world.threads()[0].nodes()[0].x - swage).norm();
    EXPECT_NEAR(n.attachmentError, off, 1e-15);
    worstSwage = std::max(worstSwage, off);
  }
  const NeedleState& n = world.needle(needle);
  std::printf("needle: carried %.4f m and turned %.3f rad; rigid with the jaws to %.1e m, thread end within %.2e m "
              "of the swage, swage force %.3e N, load fraction %.2e\n",
              (world.instrument(driver).pose.tip - driverAcross(def, placed.pose, 0.5 * kPi).pose.tip).norm(),
              world.instrument(driver).pose.orientation.angularDistance(
                  driverAcross(def, placed.pose, 0.5 * kPi).pose.orientation),
              worstRigid, worstSwage, n.swageForce.norm(), n.loadFraction);
  EXPECT_NEAR(world.instrument(driver).pose.tip.x(), 0.02, 1e-12);
  EXPECT_LT(worstRigid, 1e-15);
  EXPECT_LT(worstSwage, 0.1 * 0.5 * td.material.collisionDiameter);
}

// Held still at the top of its arc, the needle carries a 3 cm thread hanging from its swage:
// the swage force is the thread's weight, and the bending moment at the grasp that weight
// times the horizontal lever arm R (swage at x = R, grasp at x = 0).
TEST(Needle, SwageCarriesTheHangingThreadsWeight) {
  WorldDef w;
  World world(w);
  const NeedleDef def = sh1();
  const ThreadDef td = hangingThread(def, 0.03, 30);
  const int thread = world.createThread(td);
  NeedleDef placed = def;
  placed.pose = upright();
  const int needle = world.addNeedle(placed, thread);
  const int driver = world.addInstrument(driverAcross(def, placed.pose, 0.5 * kPi));
  closeOn(world, driver, needle);
  for (int s = 0; s < 200; ++s) ASSERT_EQ(world.step().nanCount, 0);
  const NeedleState& n = world.needle(needle);
  const Real weight = td.material.linearDensity() * td.length * 9.81;
  std::printf("needle: swage force (%.2e, %.2e, %.5e) N, weight %.5e N; grasp moment %.5e N m (R W %.5e), load "
              "fraction %.2e\n",
              n.swageForce.x(), n.swageForce.y(), n.swageForce.z(), weight, n.graspMoment, def.arcRadius * weight,
              n.loadFraction);
  // As the grasp test (2% there; a thread hanging straight from rest swings by nothing).
  EXPECT_NEAR(n.swageForce.z(), -weight, 1e-3 * weight);
  EXPECT_LT(n.swageForce.head<2>().norm(), 1e-3 * weight);
  EXPECT_NEAR(n.graspMoment, def.arcRadius * weight, 1e-3 * def.arcRadius * weight);
  EXPECT_NEAR(n.bendingMoment, n.graspMoment, 1e-12 * n.graspMoment);
  EXPECT_NEAR(n.loadFraction, n.bendingMoment / needleYieldMoment(def), 1e-15);
  EXPECT_EQ(world.needle(needle).attachment.segment, 0);
}

// The needle held at 2/3 of its arc (120 degrees from the swage) and a thread pulled down from
// its swage by a force F at its far end (zero gravity): the swage force is F, the bending
// moment at the grasp F times the horizontal lever arm R (1 - cos 120 deg) = 1.5 R, the largest
// along the arc (it grows monotonically towards the grasp), and past the wire's elastic limit
// a Bent event.
struct PullResult {
  Vec3 swageForce;
  Real graspMoment, bendingMoment, loadFraction;
  int bentEvents;
  bool bent;
};
PullResult pullAtTheSwage(Real F) {
  WorldDef w;
  w.gravity.setZero();
  World world(w);
  const NeedleDef def = sh1();
  ThreadDef td = hangingThread(def, 0.02, 10);
  td.loads.push_back({10, Vec3(0, 0, -F), Vec3::Zero(), 0.02, 0.005});
  const int thread = world.createThread(td);
  NeedleDef placed = def;
  placed.pose = upright();
  const int needle = world.addNeedle(placed, thread);
  const int driver = world.addInstrument(driverAcross(def, placed.pose, 2 * kPi / 3));
  closeOn(world, driver, needle);
  PullResult r{};
  for (int s = 0; s < 60; ++s) {
    const StepReport rep = world.step();
    EXPECT_EQ(rep.nanCount, 0);
    for (const NeedleEvent& e : world.needleEvents()) r.bentEvents += e.kind == NeedleEventKind::Bent;
  }
  const NeedleState& n = world.needle(needle);
  r = {n.swageForce, n.graspMoment, n.bendingMoment, n.loadFraction, r.bentEvents, n.bent};
  return r;
}

TEST(Needle, BendingMomentIsThePullTimesItsLeverArm) {
  const NeedleDef def = sh1();
  const Real arm = def.arcRadius * (1 - std::cos(2 * kPi / 3));
  const Real yield = needleYieldMoment(def);
  for (const Real F : {0.5, 2.0}) {
    const PullResult r = pullAtTheSwage(F);
    std::printf("needle: pull %.2f N: swage force %.6f N, grasp moment %.5e N m (F * 1.5 R = %.5e), yield moment "
                "%.4e N m, load fraction %.4f, %d Bent event(s)\n",
                F, r.swageForce.norm(), r.graspMoment, F * arm, yield, r.loadFraction, r.bentEvents);
    // A straight inextensible thread carries its end load unchanged: the rows' impulse over h.
    EXPECT_NEAR(r.swageForce.z(), -F, 1e-6 * F);
    EXPECT_NEAR(r.graspMoment, F * arm, 1e-6 * F * arm);
    EXPECT_NEAR(r.bendingMoment, r.graspMoment, 1e-12 * r.graspMoment);
    EXPECT_NEAR(r.loadFraction, F * arm / yield, 1e-6 * F * arm / yield);
    const bool beyond = F * arm > yield;
    EXPECT_EQ(r.bent, beyond);
    EXPECT_EQ(r.bentEvents, beyond ? 1 : 0);
  }
}

// A thread dropped across the top of a resting needle's arch lies on the wire: no deeper than a
// tenth of its radius at any step, and it ends at rest on the top of the arc.
TEST(Needle, ThreadRestsOnTheNeedle) {
  WorldDef w;
  World world(w);
  const NeedleDef def = sh1();
  NeedleDef placed = def;
  placed.pose = upright();
  const int needle = world.addNeedle(placed);
  ThreadDef td;
  td.material = test::vicryl30();
  const Real r = 0.5 * td.material.collisionDiameter;
  td.length = 0.02;
  td.segments = 20;
  const Real onTop = def.arcRadius + def.wireRadius + r;
  td.start = Vec3(0, -0.01, onTop + 1e-5);
  td.direction = Vec3::UnitY();
  world.createThread(td);
  Real penetration = 0;
  while (world.time() < 0.3 - 0.5 * w.timeStep) {
    const StepReport rep = world.step();
    ASSERT_EQ(rep.nanCount, 0);
    ASSERT_FALSE(rep.diverged);
    penetration = std::max(penetration, rep.maxShapePenetration);
  }
  const ThreadNode& middle = world.threads()[0].nodes()[10];
  const NeedleState& n = world.needle(needle);
  const Real weight = td.material.linearDensity() * td.length * 9.81;
  std::printf("needle: thread middle %.2e m off the wire's top, speed %.2e m/s, max penetration %.2e m (0.1 r = "
              "%.2e), contact force %.3e N (weight %.3e N)\n",
              middle.x.z() - onTop, middle.v.norm(), penetration, 0.1 * r, n.contactForce, weight);
  EXPECT_LT(penetration, 0.1 * r);
  EXPECT_NEAR(middle.x.z(), onTop, 0.1 * r);
  EXPECT_NEAR(middle.x.x(), 0, 0.1 * r);
  // At rest on the wire, which carries the whole weight (the ends overhang by 1 cm and sag by
  // q L^4 / 8 EI, under a micrometre).
  EXPECT_NEAR(n.contactForce, weight, 1e-3 * weight);
  EXPECT_EQ(n.bendingMoment, 0);  // free: its support is not modelled
}

// A grasped needle lifted at 0.1 m/s under a thread lying across the top of its arc: the
// capsules are moving shapes, so the thread is lifted with the wire (its velocity in the contact
// targets), never through it.
TEST(Needle, ThreadOnALiftedNeedleIsLifted) {
  WorldDef w;
  World world(w);
  const NeedleDef def = sh1();
  NeedleDef placed = def;
  placed.pose = upright();
  const int needle = world.addNeedle(placed);
  // Held at 30 degrees from the swage, 6 mm to the side of the thread at the top.
  InstrumentDef dd = driverAcross(def, placed.pose, kPi / 6);
  dd.maxSpeed = 0.1;
  const int driver = world.addInstrument(dd);
  closeOn(world, driver, needle);
  ThreadDef td;
  td.material = test::vicryl30();
  const Real r = 0.5 * td.material.collisionDiameter;
  td.length = 0.02;
  td.segments = 20;
  const Real onTop = def.arcRadius + def.wireRadius + r;
  td.start = Vec3(0, -0.01, onTop);
  td.direction = Vec3::UnitY();
  world.createThread(td);
  InstrumentPose up = world.instrument(driver).pose;
  up.tip.z() += 1;
  world.setInstrumentTarget(driver, up);
  Real penetration = 0;
  const Real start = world.time();
  while (world.time() < start + 0.2 - 0.5 * w.timeStep) {
    const StepReport rep = world.step();
    ASSERT_EQ(rep.nanCount, 0);
    ASSERT_FALSE(rep.diverged);
    penetration = std::max(penetration, rep.maxShapePenetration);
  }
  const NeedleState& n = world.needle(needle);
  const ThreadNode& middle = world.threads()[0].nodes()[10];
  const Real lift = n.pose.position.z();
  std::printf("needle: lifted %.4f m, thread middle %.4f m, velocity (%.1e, %.1e, %.5f) m/s, max penetration %.2e m, "
              "contact force %.3e N\n",
              lift, middle.x.z() - onTop, middle.v.x(), middle.v.y(), middle.v.z(), penetration, n.contactForce);
  EXPECT_NEAR(lift, 0.02, 1e-9);  // 0.1 m/s for 0.2 s
  EXPECT_NEAR(middle.x.z() - onTop, lift, 0.1 * r);
  EXPECT_LT(penetration, 0.1 * r);
  // Where it touches, the thread moves with the wire: 0.1 m/s up.
  EXPECT_NEAR(middle.v.z(), 0.1, 1e-3 * 0.1);
  // Lifted steadily, the needle carries the thread's weight at the top of its arc: on the tip
  // side of the grasp, with the horizontal lever arm R cos 30 deg.
  const Real weight = td.material.linearDensity() * td.length * 9.81;
  const Real arm = def.arcRadius * std::cos(kPi / 6);
  std::printf("needle: contact force %.5e N (weight %.5e N), grasp moment %.5e N m (W R cos 30 = %.5e)\n",
              n.contactForce, weight, n.graspMoment, weight * arm);
  EXPECT_NEAR(n.contactForce, weight, 1e-3 * weight);
  EXPECT_NEAR(n.graspMoment, weight * arm, 1e-3 * weight * arm);
}

// A needle swaged to the last point of a thread (placed by needlePoseAtSwage so that it continues
// the thread's line); scissors cut the thread at node 18: the swage keeps the tail piece,
// renumbered, and still holds it.
TEST(Needle, CutThreadStaysOnTheSwage) {
  World world(test::weightlessWorld());
  const ThreadDef d = test::threeCentimetreThread();
  const int thread = world.createThread(d);
  NeedleDef def = sh1();
  const Vec3 swage(0.015, 0, 0);
  def.pose = needlePoseAtSwage(def, swage, -Vec3::UnitX(), Vec3::UnitZ());
  EXPECT_LT((def.pose.toWorld(needleArcPoint(def, 0)) - swage).norm(), 1e-15);
  EXPECT_LT((def.pose.rotation * needleArcTangent(def, 0) - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_LT((def.pose.rotation.col(2) - Vec3::UnitZ()).norm(), 1e-15);
  const int needle = world.addNeedle(def, thread, ThreadEnd::Last);
  EXPECT_EQ(world.needle(needle).attachment.segment, 29);
  EXPECT_EQ(world.needle(needle).attachment.u, 1);

  InstrumentDef sd = test::driverAt(Vec3(0.0033, 0, 0), Vec3::UnitY(), Vec3::UnitZ(), 0.3);
  sd.kind = InstrumentKind::Scissors;
  const int scissors = world.addInstrument(sd);
  InstrumentPose close = world.instrument(scissors).pose;
  close.jaw = 0;
  world.setInstrumentTarget(scissors, close);
  int cuts = 0, detached = 0;
  // Until the cut and 5 steps on: the closed blades stay round the new ends, which drift into
  // their wedge; there a squeeze broke the tail 9 steps after the cut (the contact solve's
  // matter, not the swage's).
  for (int s = 0, after = 0; s < 40 && after < 5; ++s) {
    ASSERT_EQ(world.step().nanCount, 0);
    for (const InstrumentEvent& e : world.instrumentEvents()) cuts += e.kind == InstrumentEventKind::Cut;
    for (const NeedleEvent& e : world.needleEvents()) detached += e.kind == NeedleEventKind::Detached;
    after += cuts > 0;
  }
  ASSERT_EQ(cuts, 1);
  EXPECT_EQ(detached, 0);
  const Grasp& a = world.needle(needle).attachment;
  ASSERT_EQ(world.threads().size(), 2u);
  EXPECT_EQ(a.thread, 1);
  EXPECT_EQ(a.segment, 11);  // the tail's last of 12 segments
  // As the driver's grasp after a cut (cut_test.cpp): the new ends' overlap pushes them apart.
  std::printf("needle: after the cut the swage holds thread %d segment %d, %.2e m off\n", a.thread, a.segment,
              world.needle(needle).attachmentError);
  EXPECT_LT(world.needle(needle).attachmentError, 1e-6);
}

// A compliant thread clamped at its first node, its last swaged to a needle that a driver pulls
// straight away at 0.5 m/s: the thread breaks at rupture; a break of the swage segment detaches
// the needle (Detached), any other leaves the free piece on the swage. Long before that the
// needle, held a quarter turn from its swage (lever arm R), passed its elastic limit (M_y / R
// = 1.4 N): one Bent event.
TEST(Needle, BrokenThreadDetachesOrStaysOnTheSwage) {
  World world(test::weightlessWorld());
  const ThreadDef d = test::clampedCompliantThread();
  const int thread = world.createThread(d);
  NeedleDef def = sh1();
  def.pose = needlePoseAtSwage(def, Vec3(0.02, 0, 0), -Vec3::UnitX(), Vec3::UnitZ());
  const int needle = world.addNeedle(def, thread, ThreadEnd::Last);
  const Real a = 0.5 * kPi;
  const Vec3 radial = def.pose.rotation * Vec3(std::cos(a), std::sin(a), 0);
  const int driver = world.addInstrument(
      test::driverAt(def.pose.toWorld(needleArcPoint(def, a)), def.pose.rotation.col(2), radial, 0.16));
  closeOn(world, driver, needle);
  InstrumentPose target = world.instrument(driver).pose;
  target.tip.x() += 0.01;
  world.setInstrumentTarget(driver, target);
  std::vector<BreakEvent> breaks;
  int detached = 0, bent = 0;
  Real bentAt = 0;
  for (int s = 0; s < 40 && breaks.empty(); ++s) {
    ASSERT_EQ(world.step().nanCount, 0);
    breaks = world.breakEvents();
    for (const NeedleEvent& e : world.needleEvents()) {
      detached += e.kind == NeedleEventKind::Detached;
      if (e.kind == NeedleEventKind::Bent) ++bent, bentAt = e.moment;
    }
  }
  ASSERT_EQ(breaks.size(), 1u);
  EXPECT_EQ(bent, 1);
  EXPECT_GT(bentAt, needleYieldMoment(def));
  const Grasp& g = world.needle(needle).attachment;
  std::printf("needle: bent at %.3e N m (yield %.3e N m); thread broke at segment %d at %.2f N; swage %s\n", bentAt,
              needleYieldMoment(def), breaks[0].segment, breaks[0].tension,
              g.active() ? "keeps the free piece" : "detached");
  if (breaks[0].segment == 9) {
    EXPECT_EQ(detached, 1);
    EXPECT_FALSE(g.active());
  } else {
    EXPECT_EQ(detached, 0);
    ASSERT_TRUE(g.active());
    EXPECT_EQ(g.thread, breaks[0].newThread);
    EXPECT_EQ(g.segment, 9 - breaks[0].segment - 1);
  }
}

// The scene clearance of a held upright needle (its lowest points, swage and tip, at z = 0)
// over a floor 1 mm below: a plane gives 1 mm - r exactly; lowered 1.5 mm it overlaps by
// 0.7 mm. A one-triangle mesh floor is a shell: 0.8 mm above it, and once the wire crosses it the
// clearance is negative (the sample nearest the crossing is within half a sample spacing of it).
TEST(Needle, SceneClearanceIsReported) {
  for (const bool mesh : {false, true}) {
    WorldDef w;
    w.gravity.setZero();
    World world(w);
    Shape floor;
    if (mesh) {
      floor.type = ShapeType::Mesh;
      floor.mesh = std::make_shared<TriangleMesh>(
          std::vector<Vec3>{Vec3(-0.05, -0.05, 0), Vec3(0.05, -0.05, 0), Vec3(0, 0.05, 0)},
          std::vector<std::array<int, 3>>{{0, 1, 2}});
    } else {
      floor.type = ShapeType::Plane;
    }
    floor.pose.position = Vec3(0, 0, -1e-3);
    world.addShape(floor);
    NeedleDef def = sh1();
    def.pose = upright();
    def.pose.position.z() += 2e-3;  // 1.8 mm clear: beyond the 1 mm reach
    const int needle = world.addNeedle(def);
    const int driver = world.addInstrument(driverAcross(def, def.pose, 0.5 * kPi));
    closeOn(world, driver, needle);
    EXPECT_EQ(world.needle(needle).sceneShape, -1);
    EXPECT_EQ(world.needle(needle).sceneClearance, std::numeric_limits<Real>::infinity());
    InstrumentPose target = world.instrument(driver).pose;
    target.tip.z() -= 2e-3;
    world.setInstrumentTarget(driver, target);
    for (int s = 0; s < 10; ++s) world.step();
    const Real above = world.needle(needle).sceneClearance;
    EXPECT_EQ(world.needle(needle).sceneShape, 0);
    EXPECT_NEAR(above, 1e-3 - def.wireRadius, 1e-12);
    target.tip.z() -= 1.5e-3;
    world.setInstrumentTarget(driver, target);
    for (int s = 0; s < 10; ++s) world.step();
    const Real through = world.needle(needle).sceneClearance;
    std::printf("needle: %s floor, clearance %.4e m above it, %.4e m lowered through it\n", mesh ? "mesh" : "plane",
                above, through);
    if (mesh) {
      const Real spacing = def.arcRadius * def.arcAngle / needleCapsuleCount(def) / 4;
      EXPECT_LT(through, -def.wireRadius + 0.5 * spacing);
      EXPECT_GE(through, -def.wireRadius);
    } else {
      EXPECT_NEAR(through, -0.5e-3 - def.wireRadius, 1e-12);
    }
  }
}

// Opening the jaws lets the needle go: it rests where it was, the driver moves on without it,
// and closing on it again grasps it again.
TEST(Needle, ReleasedNeedleRestsWhereItWasLetGo) {
  WorldDef w;
  w.gravity.setZero();
  World world(w);
  const NeedleDef def = sh1();
  NeedleDef placed = def;
  placed.pose = upright();
  const int needle = world.addNeedle(placed);
  const int driver = world.addInstrument(driverAcross(def, placed.pose, 0.5 * kPi));
  closeOn(world, driver, needle);
  InstrumentPose target = world.instrument(driver).pose;
  target.tip.y() += 2e-3;  // along the jaws: the needle slides to 2 mm nearer their hinge
  world.setInstrumentTarget(driver, target);
  for (int s = 0; s < 10; ++s) world.step();
  const Pose held = world.needle(needle).pose;
  EXPECT_NEAR(held.position.y(), 2e-3, 1e-12);
  target.jaw = 0.6;
  world.setInstrumentTarget(driver, target);
  int releases = 0;
  for (int s = 0; s < 30; ++s) {
    world.step();
    for (const NeedleEvent& e : world.needleEvents()) releases += e.kind == NeedleEventKind::Release;
  }
  EXPECT_EQ(releases, 1);
  ASSERT_FALSE(world.needle(needle).grasp.active());
  // Opening moves the jaws only; the needle stays exactly where it was when it was let go.
  const Pose rest = world.needle(needle).pose;
  target.tip.x() += 0.01;
  world.setInstrumentTarget(driver, target);
  for (int s = 0; s < 30; ++s) world.step();
  EXPECT_EQ(world.needle(needle).pose.position, rest.position);
  EXPECT_EQ(world.needle(needle).pose.rotation, rest.rotation);
  EXPECT_NEAR((rest.position - held.position).norm(), 0, 1e-12);
}

// The other driver closing on a held needle takes it over (Release by the first, Grasp by the
// second) and carries it; removing that driver lets it rest (Release).
TEST(Needle, SecondDriverTakesTheNeedleOver) {
  WorldDef w;
  w.gravity.setZero();
  World world(w);
  NeedleDef def = sh1();
  def.pose = upright();
  const int needle = world.addNeedle(def);
  const int left = world.addInstrument(driverAcross(def, def.pose, 0.5 * kPi));
  const int right = world.addInstrument(driverAcross(def, def.pose, kPi / 6));
  closeOn(world, left, needle);
  EXPECT_EQ(world.needle(needle).grasp.instrument, left);
  InstrumentPose target = world.instrument(right).pose;
  target.jaw = 0;
  world.setInstrumentTarget(right, target);
  std::vector<NeedleEvent> events;
  for (int s = 0; s < 5; ++s) {
    world.step();
    events.insert(events.end(), world.needleEvents().begin(), world.needleEvents().end());
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, NeedleEventKind::Release);
  EXPECT_EQ(events[0].instrument, left);
  EXPECT_EQ(events[1].kind, NeedleEventKind::Grasp);
  EXPECT_EQ(events[1].instrument, right);
  EXPECT_NEAR(world.needle(needle).grasp.angle, kPi / 6, 1e-9);
  target.tip.z() += 1e-3;
  world.setInstrumentTarget(right, target);
  for (int s = 0; s < 5; ++s) world.step();
  EXPECT_NEAR(world.needle(needle).pose.position.z(), 1e-3, 1e-12);
  world.removeInstrument(right);
  ASSERT_EQ(world.needleEvents().size(), 1u);
  EXPECT_EQ(world.needleEvents()[0].kind, NeedleEventKind::Release);
  EXPECT_FALSE(world.needle(needle).grasp.active());
  const Vec3 rest = world.needle(needle).pose.position;
  for (int s = 0; s < 5; ++s) world.step();
  EXPECT_EQ(world.needle(needle).pose.position, rest);
}

// The state hash covers the needle's pose: equal worlds hash equal, a needle 1 um away does not,
// and so does a needle carried by its driver against one left alone.
TEST(Needle, StateHashFollowsThePose) {
  auto make = [](const Vec3& offset) {
    auto world = std::make_unique<World>(WorldDef{});
    NeedleDef def = sh1();
    def.pose = upright();
    def.pose.position += offset;
    world->addNeedle(def);
    return world;
  };
  EXPECT_EQ(make(Vec3::Zero())->stateHash(), make(Vec3::Zero())->stateHash());
  EXPECT_NE(make(Vec3::Zero())->stateHash(), make(Vec3(1e-6, 0, 0))->stateHash());

  auto carried = [](bool move) {
    World world(WorldDef{});
    NeedleDef def = sh1();
    def.pose = upright();
    const int needle = world.addNeedle(def);
    const int driver = world.addInstrument(driverAcross(def, def.pose, 0.5 * kPi));
    closeOn(world, driver, needle);
    InstrumentPose target = world.instrument(driver).pose;
    if (move) target.tip.z() += 1e-3;
    world.setInstrumentTarget(driver, target);
    for (int s = 0; s < 5; ++s) world.step();
    return std::make_pair(world.stateHash(), world.needle(needle).pose.position);
  };
  const auto still = carried(false), again = carried(false), moved = carried(true);
  EXPECT_EQ(still.first, again.first);
  EXPECT_NE(still.first, moved.first);
  EXPECT_NEAR(moved.second.z() - still.second.z(), 1e-3, 1e-12);
}

}  // namespace
}  // namespace engine
