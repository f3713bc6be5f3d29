// Pinches: a kinematic jaw pressing the thread against a static surface with no room between
// them. The jaw cannot be stopped, so the thread stays on the surface and the jaw passes through
// it there (World::dropPinchedContacts). Before, the solve answered the two contacts no motion
// keeps with impulses no thread carries: 62 N two steps after the jaw touched, and the thread
// broke (17.4 N).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// A 3 cm thread (48 segments, the 0.625 mm of a knot's resolution) lying along x on a plane
// (mu 0.3) under gravity, and a driver whose jaws lie across it along y, their middle axis
// 1 mm above its top, opened by `jaw`; the driver moves at `speed` (50 mm/s unless told).
struct ThreadUnderJaws {
  World world{[] {
    WorldDef w;
    w.solver.dampingStiffness = 1e-3;  // the exercise's
    return w;
  }()};
  ThreadDef thread;
  InstrumentDef def;
  int driver = -1;
  Real r = 0;

  explicit ThreadUnderJaws(Real jaw, Real speed = 0.05) {
    Shape plane;
    plane.type = ShapeType::Plane;
    plane.friction = 0.3;
    world.addShape(plane);
    thread.material = test::vicryl30();
    thread.length = 0.03;
    thread.segments = 48;
    r = 0.5 * thread.material.collisionDiameter;
    thread.start = Vec3(-0.015, 0, r);
    world.createThread(thread);
    def.maxSpeed = speed;
    def.pose.orientation = test::jawFrame(Vec3::UnitY(), Vec3::UnitZ());
    def.pose.tip = Vec3(0.001, 0.5 * def.geometry.jawLength, 2 * r + 2 * def.geometry.jawRadius + 1e-3);
    def.pose.jaw = jaw;
    driver = world.addInstrument(def);
  }
  // The tip height at which the closed jaws' underside is `depth` below the plane.
  Real tipBelow(Real depth) const { return 2 * def.geometry.jawRadius - depth; }
  Real weight() const { return thread.material.linearDensity() * thread.length * 9.81; }
};

struct Extent {
  Real lowest = 1, highest = -1;
};
Extent heights(const Thread& t) {
  Extent e;
  for (const ThreadNode& n : t.nodes()) e.lowest = std::min(e.lowest, n.x.z()), e.highest = std::max(e.highest, n.x.z());
  return e;
}

// What pressing the closed jaws down until their underside is `depth` below the plane does over
// `steps` steps, raised back from step `raise` on (never if negative); unbroken throughout.
struct Pressing {
  Real tension = 0;   // the largest of any step [N]
  Real jawForce = 0;  // the largest on the jaws [N]
  Extent first;       // of the first thread's nodes, over all steps
  int pinchedSteps = 0;
  int pinchedAtEnd = 0;
};
Pressing pressJaws(ThreadUnderJaws& scene, Real depth, int steps, int raise) {
  World& world = scene.world;
  InstrumentPose down = scene.def.pose;
  down.tip.z() = scene.tipBelow(depth);
  world.setInstrumentTarget(scene.driver, down);
  Pressing p;
  p.first = {scene.r, scene.r};
  for (int s = 0; s < steps; ++s) {
    if (s == raise) world.setInstrumentTarget(scene.driver, scene.def.pose);
    const StepReport rep = world.step();
    EXPECT_EQ(rep.nanCount, 0);
    EXPECT_FALSE(rep.diverged);
    EXPECT_EQ(rep.breaks, 0) << "at " << world.time() << " s";
    if (rep.breaks > 0 || rep.diverged) break;
    p.tension = std::max(p.tension, rep.maxTension);
    p.jawForce = std::max(p.jawForce, world.instrument(scene.driver).contactForce);
    const Extent e = heights(world.threads()[0]);
    p.first.lowest = std::min(p.first.lowest, e.lowest);
    p.first.highest = std::max(p.first.highest, e.highest);
    p.pinchedSteps += rep.pinched > 0;
    p.pinchedAtEnd = rep.pinched;
  }
  return p;
}

// Closed jaws lowered onto the thread until their underside is 1 mm below the plane (a jaw's
// whole radius: the jaws sink into the dome and the lower jaw's axis passes the thread), held,
// then raised clear. The thread lies free on the plane: nothing pulls it but friction, which can
// pull with at most mu times its weight (6.6e-6 N), so no tension beyond that; it stays on the
// plane within the contacts' allowance, unbroken, where it was.
TEST(Pinch, ClosedJawsPressedThroughThreadOnAPlaneLeaveItLying) {
  ThreadUnderJaws scene(0);
  const Real r = scene.r;
  const std::vector<ThreadNode> start = scene.world.threads()[0].nodes();
  const Pressing p = pressJaws(scene, 1e-3, 300, 150);
  Real moved = 0;
  for (std::size_t i = 0; i < start.size(); ++i)
    moved = std::max(moved, (scene.world.threads()[0].nodes()[i].x - start[i].x).norm());
  std::printf("pinch: %d steps pinched, max tension %.2e N (mu W %.2e N), heights %.3f..%.3f r, moved %.2e m\n",
              p.pinchedSteps, p.tension, 0.3 * scene.weight(), p.first.lowest / r, p.first.highest / r, moved);
  EXPECT_EQ(scene.world.threads().size(), 1u);
  EXPECT_EQ(p.pinchedAtEnd, 0);  // raised clear
  // Pressed from 0.04 s (the jaws reach the thread) until they are raised past it.
  EXPECT_GT(p.pinchedSteps, 100);
  EXPECT_LT(p.tension, 0.3 * scene.weight());
  EXPECT_GT(p.first.lowest, r - 0.1 * r);
  EXPECT_LT(p.first.highest, r + 0.1 * r);
  EXPECT_LT(moved, 0.1 * r);
}

// The same pressed slowly, at 5 mm/s, to 0.3 mm below the plane: the jaw closes 5 um a step,
// less than the contacts' allowance (a tenth of the thread's radius, 12.5 um), but on thread
// already touching both surfaces the rows ask for room there is none of. Before, it was no
// pinch until the jaw had sunk past the allowance: 6.4 N in the thread, flung 19.5 r up, as a
// slowly lowered driver broke the tail on the dome (18.3 kN on its jaws in one step, README).
TEST(Pinch, ClosedJawsPressedSlowlyOnThreadOnAPlaneLetItThrough) {
  ThreadUnderJaws scene(0, 0.005);
  const Real r = scene.r;
  const Pressing p = pressJaws(scene, 0.3e-3, 300, -1);
  std::printf("slow pinch: %d steps pinched, max tension %.2e N (mu W %.2e N), heights %.3f..%.3f r\n",
              p.pinchedSteps, p.tension, 0.3 * scene.weight(), p.first.lowest / r, p.first.highest / r);
  // Touching from 0.2 s (1 mm at 5 mm/s) on: 100 steps.
  EXPECT_GE(p.pinchedSteps, 95);
  EXPECT_LT(p.tension, 0.3 * scene.weight());
  EXPECT_GT(p.first.lowest, r - 0.1 * r);
  EXPECT_LT(p.first.highest, r + 0.1 * r);
}

// A strand pressed onto another strand that lies on the plane: a second thread laid along the
// jaws (y), under their middle axis, across the first (lying on the plane) where the jaws come
// down, and the closed jaws lowered until their underside is 1 mm below the plane, held and
// raised, as a driver's jaw lowered onto the tail on the dome presses a wrap round it into the
// tail. Before, the thread broke in the first step the jaw touched it (rupture 17.4 N). The jaw
// still bends the upper strand down round the lower one on both sides of the crossing, where
// nothing pinches it (measured: 0.54 N of tension, 2.8 N on the jaws); the lower one is lifted
// 0.46 r at most meanwhile, and lies on the plane again once they are raised.
TEST(Pinch, ClosedJawsPressedOnAStrandLyingOnAnotherLetBothThrough) {
  ThreadUnderJaws scene(0);
  const Real r = scene.r;
  ThreadDef across = scene.thread;
  across.start = Vec3(scene.def.pose.tip.x(), -0.015, 3 * r);
  across.direction = Vec3::UnitY();
  scene.world.createThread(across);
  const Pressing p = pressJaws(scene, 1e-3, 300, 150);
  const Extent lower = heights(scene.world.threads()[0]), upper = heights(scene.world.threads()[1]);
  std::printf("stacked pinch: %d steps pinched, max tension %.2e N, jaws %.2e N, lower %.3f..%.3f r (%.3f..%.3f r "
              "while pressed), upper %.3f..%.3f r\n",
              p.pinchedSteps, p.tension, p.jawForce, lower.lowest / r, lower.highest / r, p.first.lowest / r,
              p.first.highest / r, upper.lowest / r, upper.highest / r);
  EXPECT_EQ(scene.world.threads().size(), 2u);
  EXPECT_GT(p.pinchedSteps, 100);
  EXPECT_LT(p.tension, 0.1 * scene.thread.material.ruptureForce);
  EXPECT_GT(lower.lowest, r - 0.1 * r);
  EXPECT_LT(lower.highest, r + 0.1 * r);
}

// The scoop of a re-grasp: jaws opened a little (0.2 rad: the lower jaw slopes 0.1 rad, too little
// to push the thread aside against friction, mu 0.3) lowered onto thread lying on the plane until
// their middle axis is level with it, closed and raised 3.2 mm: the lower jaw passes under the
// thread through the plane, the jaws grasp it and lift it, unbroken; the grasped point follows
// the jaws within the contacts' allowance. Before, the thread broke in the first step the lower
// jaw touched it (898 N) and was never grasped.
TEST(Pinch, OpenJawsScoopThreadOffAPlaneAndGraspIt) {
  ThreadUnderJaws scene(0.2);
  World& world = scene.world;
  const Real r = scene.r;
  InstrumentPose down = scene.def.pose;
  down.tip.z() = r;
  world.setInstrumentTarget(scene.driver, down);
  for (int s = 0; s < 300; ++s) {
    if (s == 100) {
      InstrumentPose closed = down;
      closed.jaw = 0;
      world.setInstrumentTarget(scene.driver, closed);
    }
    if (s == 150) {
      InstrumentPose up = scene.def.pose;
      up.jaw = 0;
      world.setInstrumentTarget(scene.driver, up);
    }
    const StepReport rep = world.step();
    ASSERT_EQ(rep.nanCount, 0);
    ASSERT_EQ(rep.breaks, 0) << "at " << world.time() << " s";
    if (world.instrument(scene.driver).grasp.active()) {
      EXPECT_LT(rep.maxGraspError, 0.1 * r);
    }
  }
  const InstrumentState& s = world.instrument(scene.driver);
  ASSERT_TRUE(s.grasp.active());
  const Vec3 held = test::threadPoint(world.threads()[0], s.grasp.segment, s.grasp.u);
  std::printf("scoop: grasped segment %d at %.3f, held point %.3f r above the plane, %.2e m from the jaw point\n",
              s.grasp.segment, s.grasp.u, held.z() / r, (held - test::anchorPoint(s)).norm());
  // The jaws rose 3.2 mm from where they closed (tip at r, then 3.25 mm): so did the thread.
  EXPECT_GT(held.z() - r, 3e-3);
  EXPECT_LT((held - test::anchorPoint(s)).norm(), 0.1 * r);
}

// Jaws holding the thread pressed into the surface it lies on: scooped and grasped as above,
// then lowered until the held point is `depth` into the plane, held there and raised clear.
// Kinematic jaws go where they are told (the dome only shows them as an overlap), so the held
// stretch goes in with them: thread between closed jaws is reached only through them.
struct Pressed {
  Real deepest = 1, graspError = 0, tension = 0, raised = 0;  // [m], [m], [N], [m]
};
Pressed pressHeldThreadInto(Real depth) {
  ThreadUnderJaws scene(0.2);
  World& world = scene.world;
  const Real r = scene.r;
  InstrumentPose target = scene.def.pose;
  target.tip.z() = r;
  Pressed out;
  for (int s = 0; s < 450; ++s) {
    if (s == 100) target.jaw = 0;
    if (s == 150) target.tip.z() = r - depth;
    if (s == 300) target.tip.z() = r + 3.25e-3;
    world.setInstrumentTarget(scene.driver, target);
    const StepReport rep = world.step();
    EXPECT_EQ(rep.nanCount, 0);
    EXPECT_FALSE(rep.diverged) << "at " << world.time() << " s";
    EXPECT_EQ(rep.breaks, 0) << "at " << world.time() << " s";
    const InstrumentState& st = world.instrument(scene.driver);
    if (s < 150 || !st.grasp.active()) continue;
    out.tension = std::max(out.tension, rep.maxTension);
    out.graspError = std::max(out.graspError, rep.maxGraspError);
    out.deepest = std::min(out.deepest, test::threadPoint(world.threads()[0], st.grasp.segment, st.grasp.u).z() - r);
  }
  const InstrumentState& s = world.instrument(scene.driver);
  EXPECT_TRUE(s.grasp.active());
  out.raised = test::threadPoint(world.threads()[0], s.grasp.segment, s.grasp.u).z() - r;
  std::printf("pressed %.1f mm in: held point down to %.2f r, grasp error up to %.2f r, tension up to %.3g N; "
              "raised %.2f r\n",
              depth * 1e3, -out.deepest / r, out.graspError / r, out.tension, out.raised / r);
  return out;
}

// 0.3 mm (2 thread radii): about what jaws closing on thread on the dome leave, their straight
// axis under its curve. Before, the thread broke in the first step down, and shielded only across
// the jaws' width it was held 0.8 r off the jaws at 4.2 N. Now it is carried in and held within
// the contacts' allowance (0.1 r; measured 0.03 r) at 0.31 N (measured: the rod bent down by
// 0.3 mm off the plane at the jaws' edge; bounded here at twice that).
TEST(Pinch, JawsHoldingThreadPressedIntoThePlaneCarryItIn) {
  const Real r = 0.5 * test::vicryl30().collisionDiameter;
  const Pressed p = pressHeldThreadInto(0.3e-3);
  EXPECT_LT(p.deepest, -0.9 * 0.3e-3);
  EXPECT_LT(p.graspError, 0.1 * r);
  EXPECT_LT(p.tension, 0.62);
  EXPECT_GT(p.raised, 3e-3);
}

// 1 mm (6.7 radii, a jaw's whole radius): the rod cannot follow the jaws down off a rigid floor
// within their shield, so it bends hard (measured 6.42 N), but it is held (within 0.3 r; measured
// 0.25 r, and 0.16 r at 6.95 N before jammed jaw contacts beside the shield were let through
// too) and does not break (rupture 17.4 N). Shielded only across the jaws' width it broke at
// 0.6 mm.
TEST(Pinch, JawsHoldingThreadPressedAJawRadiusIntoThePlaneDoNotBreakIt) {
  const Real r = 0.5 * test::vicryl30().collisionDiameter;
  const Pressed p = pressHeldThreadInto(1e-3);
  EXPECT_LT(p.deepest, -0.9e-3);
  EXPECT_LT(p.graspError, 0.3 * r);
  EXPECT_LT(p.tension, test::vicryl30().ruptureForce);
  EXPECT_GT(p.raised, 3e-3);
}

// Two weightless 3 cm threads along x across open jaws (0.6 rad, along y, opening along z), 3 and
// 7 mm behind their tip on the jaws' middle axis, the jaws told to close. They hold one (the one
// 7 mm in) and squeeze the other between them with no room: the lower jaw passes through it.
// Before, the jaws pressed it with 9.7 MN in one step.
TEST(Pinch, JawsClosingOnThreadTheyDoNotHoldLetItThrough) {
  World world(test::weightlessWorld());
  InstrumentDef def;
  def.pose.orientation = test::jawFrame(Vec3::UnitY(), Vec3::UnitZ());
  def.pose.tip = Vec3(0, 0.010, 0);
  def.pose.jaw = 0.6;
  for (const Real y : {0.007, 0.003}) {
    ThreadDef d = test::threeCentimetreThread();
    d.start = Vec3(-0.015, y, 0);
    world.createThread(d);
  }
  const int driver = world.addInstrument(def);
  InstrumentPose target = def.pose;
  target.jaw = 0;
  world.setInstrumentTarget(driver, target);
  Real most = 0;
  while (world.time() < 0.12) {
    const StepReport r = world.step();
    ASSERT_FALSE(r.diverged);
    ASSERT_EQ(r.breaks, 0);
    most = std::max(most, world.instrument(driver).contactForce);
  }
  const InstrumentState& s = world.instrument(driver);
  ASSERT_EQ(s.pose.jaw, 0);
  ASSERT_TRUE(s.grasp.active());
  EXPECT_EQ(world.threads().size(), 2u);
  std::printf("jaws closed on two threads: holds thread %d, at most %.3g N on the jaws\n", s.grasp.thread, most);
  EXPECT_LT(most, 0.1);
}

}  // namespace
}  // namespace engine
