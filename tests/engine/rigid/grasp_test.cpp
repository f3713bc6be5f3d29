// Grasping: the jaws close on the thread and an attachment (three bilateral rows on the Bezier
// point p(u)) carries it along with the instrument.
#include <gtest/gtest.h>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// A 4 cm, 40-segment real vicryl 3-0 thread along x in zero gravity, with a needle driver
// whose jaws lie across its middle (0.1 mm off their axis), told to close. Returns the driver.
int threadUnderClosingJaws(World& world, const ThreadDef& d) {
  world.createThread(d);
  const int driver = world.addInstrument(test::driverAt(Vec3(1e-4, 0, 0), Vec3::UnitY(), Vec3::UnitZ(), 0.16));
  InstrumentPose target = world.instrument(driver).pose;
  target.jaw = 0;
  world.setInstrumentTarget(driver, target);
  return driver;
}

ThreadDef fourCentimetreThread() {
  ThreadDef d;
  d.material = test::vicryl30();
  d.length = 0.04;
  d.segments = 40;
  d.start = Vec3(-0.02, 0, 0);
  return d;
}

// The thread grasped at its middle by jaws across it, then moved 2 cm sideways at the driver's
// 0.5 m/s limit: the grasped point follows the jaw.
TEST(Grasp, GraspedPointFollowsTheJaw) {
  World world(test::weightlessWorld());
  const ThreadDef d = fourCentimetreThread();
  const int driver = threadUnderClosingJaws(world, d);
  InstrumentPose target = world.instrument(driver).target;

  int grasps = 0;
  for (int s = 0; s < 10; ++s) {
    world.step();
    for (const InstrumentEvent& e : world.instrumentEvents()) grasps += e.kind == InstrumentEventKind::Grasp;
  }
  ASSERT_EQ(grasps, 1);
  const Grasp g = world.instrument(driver).grasp;
  ASSERT_TRUE(g.active());
  EXPECT_EQ(g.thread, 0);
  EXPECT_NEAR(g.segment + g.u, 20.0, 0.2);  // the middle, 0.1 mm off the axis of the jaws

  target.tip += Vec3(0, 0, 0.02);
  world.setInstrumentTarget(driver, target);
  Real worst = 0;
  const Real start = world.time();
  while (world.time() < start + 0.06) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    ASSERT_FALSE(r.diverged);
    const InstrumentState& s = world.instrument(driver);
    ASSERT_TRUE(s.grasp.active());
    worst = std::max(worst, (test::threadPoint(world.threads()[0], g.segment, g.u) - test::anchorPoint(s)).norm());
    EXPECT_NEAR(r.maxGraspError, (test::threadPoint(world.threads()[0], g.segment, g.u) - test::anchorPoint(s)).norm(),
                1e-15);
  }
  const InstrumentState& s = world.instrument(driver);
  std::printf("grasp: moved %.4f m, grasped point within %.2e m of the jaw, grasp force %.3e N\n",
              (s.pose.tip - test::driverAt(Vec3(1e-4, 0, 0), Vec3::UnitY(), Vec3::UnitZ(), 0).pose.tip).norm(),
              worst, s.graspForce);
  EXPECT_NEAR(s.pose.tip.z(), 0.02, 1e-12);
  // The contacts' allowance: a tenth of the thread radius, 12.5 um (World::checkEndGaps).
  EXPECT_LT(worst, 0.1 * 0.5 * d.material.collisionDiameter);
}

// The jaws of the first test turn a quarter turn about their own axis while they hold the
// thread's middle. Clamped across their width, the thread turns with them and leaves them in their
// plane; held at a point only (without the jaw-plane rows) it stayed put, 0.88 mm off the plane a
// jaw radius out: through the jaws, where no contact sees it (their contacts inside the jaws are
// dropped as held).
TEST(Grasp, TheThreadLeavesTurningJawsInTheirPlane) {
  World world(test::weightlessWorld());
  const ThreadDef d = fourCentimetreThread();
  const int driver = threadUnderClosingJaws(world, d);
  InstrumentPose target = world.instrument(driver).target;
  for (int s = 0; s < 10; ++s) world.step();
  const Grasp g = world.instrument(driver).grasp;
  ASSERT_TRUE(g.active());

  target.orientation = Quat(Eigen::AngleAxis<Real>(0.5 * kPi, Vec3::UnitY())) * target.orientation;
  world.setInstrumentTarget(driver, target);
  const Real jawRadius = world.instrument(driver).def.geometry.jawRadius;
  Real deepest = 0, offPlane = 0;
  while (world.time() < 0.3) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    ASSERT_FALSE(r.solverFailed);
    deepest = std::max(deepest, r.maxShapePenetration);
    const InstrumentState& s = world.instrument(driver);
    const Thread& t = world.threads()[0];
    const Vec3 normal = s.pose.orientation * Vec3::UnitZ();
    const Vec3 held = test::threadPoint(t, g.segment, g.u);
    // A jaw radius along the thread both ways: segments 19 and 20 of 1 mm each, at u = g.u.
    for (int side : {-1, 1})
      offPlane = std::max(offPlane, std::abs(normal.dot(test::threadPoint(t, g.segment + side, g.u) - held)));
  }
  const Quat turned = world.instrument(driver).pose.orientation;
  std::printf("turning jaws: deepest overlap with a shape %.2e m, thread %.2e m off the jaw plane 1 mm out\n",
              deepest, offPlane);
  EXPECT_LT(turned.angularDistance(target.orientation), 1e-9);  // the quarter turn is done
  // Turning with the jaws, the thread stays clear of them, within the contacts' allowance (a tenth
  // of its radius, 12.5 um; World::checkEndGaps). Without the rows this reads 1e-7 m too, since
  // the contacts inside the jaws are dropped: it guards the rows, not the fault they mend.
  EXPECT_LT(deepest, 0.1 * 0.5 * d.material.collisionDiameter);
  // The rows close the whole error each step, so the exits stay within one step's tilt of the
  // plane at the 10 rad/s limit (1 mm x 10 rad/s x 1 ms = 10 um; measured 5e-10 m).
  EXPECT_LT(offPlane, 0.01 * jawRadius);
}

// A thread grasped at its start (jaws along y across it at the origin) that comes back across
// the same closed jaws 3 mm along them, 0.7 mm up: inside the upper jaw, in the region the grasp
// holds but not on the stretch held. Its contacts with the jaws count (World::dropHeldContacts),
// so it is pushed out of the upper jaw; when every contact in that region was dropped as held, a
// wrap round the closed jaws crossing the groove between them sank into them freely (1.05 mm into
// a jaw in a tightening knot). Pushed down between the closing jaws it has no room: it stays on
// the upper jaw and the lower passes through it (World::dropPinchedContacts); before, the jaws
// squeezed it out sideways with 1.2 MN over 21 substeps.
TEST(Grasp, ThreadComingBackAcrossTheHoldingJawsCollidesWithThem) {
  World world(test::weightlessWorld());
  ThreadDef d;
  d.material = test::vicryl30();
  d.centerline = {Vec3(-0.01, 0, 0), Vec3(0.006, 0, 0), Vec3(0.006, 0.003, 7e-4), Vec3(-0.01, 0.003, 7e-4)};
  d.length = 0.035;
  d.segments = 70;
  d.shapeRelaxTime = 10;  // stress-free in this shape for the test's 0.1 s
  const int driver = threadUnderClosingJaws(world, d);
  const InstrumentGeometry& geometry = world.instrument(driver).def.geometry;
  // Contacts of the stretch coming back with the jaws, between them (|x|, |z| < jawRadius), in
  // the steps after the grasp.
  int between = 0;
  int crushing = 0;      // steps with more than 10 N on the jaws
  Real closedForce = 0;  // on the jaws once they are closed
  while (world.time() < 0.1) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    ASSERT_FALSE(r.solverFailed);
    crushing += world.instrument(driver).contactForce > 10;
    if (world.instrument(driver).pose.jaw == 0)
      closedForce = std::max(closedForce, world.instrument(driver).contactForce);
    if (!world.instrument(driver).grasp.active()) continue;
    for (const Contact& c : world.contacts())
      between += !c.threadThread() && world.shapeOwner(c.shape) == driver && c.a.segment >= 40 &&
                 std::abs(c.pointA.x()) < geometry.jawRadius && std::abs(c.pointA.z()) < geometry.jawRadius;
  }
  const Grasp g = world.instrument(driver).grasp;
  ASSERT_TRUE(g.active());
  EXPECT_LT(g.segment, 30);  // the first stretch, not the one coming back
  // Measured: 314 with the held stretch (59 before the jaws pinched it), 4 when every contact
  // between the jaws was dropped.
  EXPECT_GE(between, 30);
  // The closed jaws' axes: x = 0, z = +-jawRadius, y within the jaws (tip at y = 5 mm).
  const Real r = 0.5 * d.material.collisionDiameter;
  const Thread& t = world.threads()[0];
  Real upper = 1, lower = 1;  // nearest node to each jaw's surface
  for (int i = 40; i < t.nodeCount(); ++i) {
    const Vec3& x = t.nodes()[i].x;
    if (std::abs(x.y()) > 0.5 * geometry.jawLength - geometry.jawRadius) continue;
    upper = std::min(upper, std::hypot(x.x(), x.z() - geometry.jawRadius) - geometry.jawRadius - r);
    lower = std::min(lower, std::hypot(x.x(), x.z() + geometry.jawRadius) - geometry.jawRadius - r);
  }
  std::printf("thread back across the holding jaws: %d contacts between them; its nearest node %.2e m from the "
              "upper jaw, %.2e m from the lower; closed jaws' force at most %.2e N; %d steps over 10 N\n", between,
              upper, lower, closedForce, crushing);
  EXPECT_GT(upper, -0.1 * r);
  // Through the lower jaw by its width and what it keeps off the upper: measured -3.7 r. The
  // lower jaw yields as soon as it closes on the stretch against the upper (jammed: no open gap
  // left), where it used to yield only once past the allowance (-2.2 r then, 1.8e-3 N on the
  // closed jaws). The upper jaw has pushed the stress-free stretch 0.46 mm down, so it bears on
  // it as a bent rod (measured 0.17 N).
  EXPECT_GT(lower, -4 * r);
  EXPECT_LT(closedForce, 0.3);
  // One step read 0.93 MN as the stretch first met both jaws before jammed contacts yielded too
  // (README, Pinches); without the pinch between the jaws the next read 1.2 MN too.
  EXPECT_EQ(crushing, 0);
}

// A thread clamped at one end, grasped at the other and pulled straight away at 0.5 m/s: it
// breaks at rupture (compliant, so that the tension is E A times the strain: a rigid thread
// between a clamp and a kinematic jaw has no finite answer), and the grasp either follows the free piece it holds or, if the grasped
// segment broke, is dropped with a Drop event.
TEST(Grasp, BrokenThreadMovesOrDropsTheGrasp) {
  World world(test::weightlessWorld());
  const ThreadDef d = test::clampedCompliantThread();
  world.createThread(d);
  const int driver = world.addInstrument(test::driverAt(Vec3(0.02, 0, 0), Vec3::UnitY(), Vec3::UnitZ(), 0.16));
  InstrumentPose target = world.instrument(driver).pose;
  target.jaw = 0;
  world.setInstrumentTarget(driver, target);
  for (int s = 0; s < 3; ++s) world.step();
  ASSERT_TRUE(world.instrument(driver).grasp.active());
  target.tip.x() += 0.01;
  world.setInstrumentTarget(driver, target);
  int drops = 0;
  std::vector<BreakEvent> breaks;
  for (int s = 0; s < 40 && breaks.empty(); ++s) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    breaks = world.breakEvents();
    for (const InstrumentEvent& e : world.instrumentEvents()) drops += e.kind == InstrumentEventKind::Drop;
  }
  ASSERT_EQ(breaks.size(), 1u);
  // Strain grows by 0.5 mm / 2 cm = 2.5% (8.6 N) per step: broken within a step of 17.4 N.
  EXPECT_GT(breaks[0].tension, d.material.ruptureForce);
  EXPECT_LT(breaks[0].tension, d.material.ruptureForce + 0.03 * d.material.axialStiffness());
  const Grasp& g = world.instrument(driver).grasp;
  std::printf("grasp: thread broke at segment %d at %.2f N; grasp %s\n", breaks[0].segment, breaks[0].tension,
              g.active() ? "moved to the free piece" : "dropped");
  if (breaks[0].segment == 9) {
    EXPECT_EQ(drops, 1);
    EXPECT_FALSE(g.active());
  } else {
    EXPECT_EQ(drops, 0);
    ASSERT_TRUE(g.active());
    EXPECT_EQ(g.thread, breaks[0].newThread);
    EXPECT_EQ(g.segment, 9 - breaks[0].segment - 1);
    for (int s = 0; s < 10; ++s) world.step();
    EXPECT_LT((test::threadPoint(world.threads()[g.thread], g.segment, g.u) - test::anchorPoint(world.instrument(driver)))
                  .norm(),
              1e-6);
  }
}

// A thread held along one driver's jaws, then taken 6.5 mm away by a second driver whose jaws lie
// across it with their plane `tilt` off the thread and their middle `off` from it along their
// opening direction. Returns the most tension and substeps in the 80 steps after the second
// closes, and its grasp.
struct SecondTake {
  Real tension = 0;
  int substeps = 0;
  Real moved = 0;  // of the thread's middle, between the two [m]
  Grasp grasp;
};
SecondTake takeHeldThread(Real tilt, Real off) {
  World world(test::weightlessWorld());
  world.createThread(fourCentimetreThread());
  const int along = world.addInstrument(test::driverAt(Vec3(-0.004, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), 0.16));
  const Vec3 open(std::sin(tilt), std::cos(tilt), 0);
  const int across = world.addInstrument(test::driverAt(Vec3(0.0025, 0, 0) + off * open, -Vec3::UnitZ(), open, 0.3));
  for (int id : {along, across}) {
    InstrumentPose target = world.instrument(id).pose;
    target.jaw = 0;
    world.setInstrumentTarget(id, target);
    if (id == along)
      for (int s = 0; s < 10; ++s) world.step();
  }
  const Vec3 start = test::threadPoint(world.threads()[0], 20, 0.5);
  SecondTake out;
  for (int s = 0; s < 80; ++s) {
    const StepReport r = world.step();
    EXPECT_EQ(r.nanCount, 0);
    EXPECT_FALSE(r.diverged);
    EXPECT_TRUE(world.breakEvents().empty());
    out.tension = std::max(out.tension, r.maxTension);
    out.substeps = std::max(out.substeps, r.substeps);
  }
  EXPECT_TRUE(world.instrument(along).grasp.active());
  out.grasp = world.instrument(across).grasp;
  EXPECT_TRUE(out.grasp.active());
  out.moved = (test::threadPoint(world.threads()[0], 20, 0.5) - start).norm();
  return out;
}

// The straight, inextensible stretch between the two drivers can neither turn into the second's
// plane, 0.36 rad off the thread, nor move 0.18 mm across to its jaws' middle: the jaws take the
// thread as it lies (the point where it is, its offsets across their plane kept), and the two
// grasps hold it through the thread's own axial compliance over a jaw radius. Snapped into the
// plane, the step split 15 ways, the tension read 455 N and the thread broke between the jaws;
// drawn onto the jaws' middle, the right driver taking the tail's end from the left in the knot
// read 1.7 kN in one step.
TEST(Grasp, SecondDriverTakesAHeldThreadAsItLies) {
  const Real tilt = 0.36, off = 0.18e-3;
  const SecondTake tilted = takeHeldThread(tilt, off), aligned = takeHeldThread(0, 0);
  std::printf("second driver across a held thread, %.2f rad off its plane and %.2f mm off its middle: anchor z %.3e m, "
              "offsets %.3e, %.3e m; tension at most %.3e N (%.3e N centred and along it), %d substeps at most; the "
              "middle moved %.2e m\n",
              tilt, off * 1e3, tilted.grasp.anchor.z(), tilted.grasp.planeOffset[0], tilted.grasp.planeOffset[1],
              tilted.tension, aligned.tension, tilted.substeps, tilted.moved);
  // Taken where it lies: 0.146 mm across the jaws' middle (measured), not drawn onto it.
  EXPECT_LT(tilted.grasp.anchor.z(), -0.5 * off);
  // A jaw radius either side, 0.36 rad off the plane: sin(0.36) mm each way, opposite signs.
  EXPECT_NEAR(std::abs(tilted.grasp.planeOffset[0]), std::sin(tilt) * 1e-3, 2e-5);
  EXPECT_LT(tilted.grasp.planeOffset[0] * tilted.grasp.planeOffset[1], 0);
  // Measured 3.0 mN (0.6 uN centred and along it). With the grasps rigid (their compliance 1e-12
  // of the free block's) the 33 nm by which their targets disagreed in the first step read 117 N.
  EXPECT_LT(tilted.tension, 0.01);
  EXPECT_LT(aligned.tension, 0.01);
  EXPECT_EQ(tilted.substeps, 1);
  EXPECT_LT(tilted.moved, 1e-5);
}

}  // namespace
}  // namespace engine
