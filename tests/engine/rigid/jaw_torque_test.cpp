// The jaws' drive opens them with a bounded moment (InstrumentDef::maxJawTorque): against a thread
// that pushes back harder they stay where they are (World::stalledJaws). Kinematic jaws opened
// inside a wrap that cannot give stretch the inextensible thread round them until it breaks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "tests/engine/rigid/instrument_fixtures.h"

namespace engine {
namespace {

// jawOpeningRate against the capsules themselves: a point fixed on each jaw, moved by a small
// change of the jaw angle (central difference), at a general pose.
TEST(JawTorque, OpeningRateIsTheFiniteDifferenceOfTheJawsPoints) {
  InstrumentDef def;
  InstrumentPose pose;
  pose.tip = Vec3(0.01, -0.02, 0.03);
  pose.orientation = Quat(Eigen::AngleAxis<Real>(0.7, Vec3(1, 2, -1).normalized()));
  pose.jaw = 0.3;
  const Real eps = 1e-6;
  for (int part = 0; part < kInstrumentShapes; ++part) {
    // 3 mm from the capsule's centre along its axis, and 0.4 mm off it
    const Vec3 onCapsule(0.2e-3, 0.4e-3, 3e-3);
    const auto pointAt = [&](Real jaw) {
      InstrumentPose p = pose;
      p.jaw = jaw;
      const Shape s = instrumentShapes(def, p, p, 0)[part];
      return Vec3(s.pose.position + s.pose.rotation * onCapsule);
    };
    const Vec3 fd = (pointAt(pose.jaw + eps) - pointAt(pose.jaw - eps)) / (2 * eps);
    const Vec3 rate = jawOpeningRate(def, pose, part, pointAt(pose.jaw));
    EXPECT_LT((rate - fd).norm(), 1e-8) << "part " << part << ": " << rate.transpose() << " vs " << fd.transpose();
  }
}

// Closed jaws along y (opening along z), a 5-0 thread laid half round the upper jaw at mid-jaw
// (test::drapedOverUpperJaw: its bending force is small against the loads). The ends are either pulled down with `tension` N each or clamped; after 0.1 s
// the jaws are told to open to 0.4 rad.
struct DrapedOpening {
  Real jaw = 0;          // the jaws' angle 0.2 s after told to open [rad]
  int stalledSteps = 0;  // steps in which they could not open
  Real moment = 0;       // the thread's moment against opening in the last step [N m]
  Real settledTension = 0;  // before the command [N]
  Real maxTension = 0;      // from the command on [N]
  int breaks = 0;
};

DrapedOpening openUnderDrapedThread(Real tension, bool clamped, Real maxJawTorque) {
  World world(test::weightlessDamped());
  InstrumentDef def = test::driverAt(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), 0);
  def.maxJawTorque = maxJawTorque;
  const int driver = world.addInstrument(def);
  ThreadDef d = test::drapedOverUpperJaw(def.geometry);
  if (clamped) {
    d.clamps.push_back({0, true, true});
    d.clamps.push_back({d.segments, true, true});
  } else {
    d.loads.push_back({0, Vec3(0, 0, -tension), Vec3::Zero(), 0, 0});
    d.loads.push_back({-1, Vec3(0, 0, -tension), Vec3::Zero(), 0, 0});
  }
  world.createThread(d);

  DrapedOpening out;
  InstrumentPose open = def.pose;
  open.jaw = 0.4;
  while (world.time() < 0.3 - 1e-9) {
    const bool told = world.time() > 0.1 - 1e-9;
    if (told) world.setInstrumentTarget(driver, open);
    const StepReport r = world.step();
    EXPECT_EQ(r.nanCount, 0);
    EXPECT_FALSE(r.diverged);
    out.stalledSteps += r.stalledJaws;
    if (told) out.maxTension = std::max(out.maxTension, r.maxTension);
    else out.settledTension = r.maxTension;
    out.breaks += r.breaks;
  }
  const InstrumentState& s = world.instrument(driver);
  out.jaw = s.pose.jaw;
  out.moment = s.jawLoad / world.def().timeStep;
  std::printf("draped %s, %.2f N, drive %.3g N m: jaws at %.3f rad, %d steps stalled, moment %.4f N m, "
              "tension %.3g N before, %.3g N at most after, %d breaks\n",
              clamped ? "clamped" : "pulled", tension, maxJawTorque, out.jaw, out.stalledSteps, out.moment,
              out.settledTension, out.maxTension, out.breaks);
  return out;
}

// Quasi-statically the thread's moment against the upper jaw is its pull on the jaw, 2 T down,
// times the jaw point's rise per radian, half the 5 mm from the hinge: T times 5 mm, so the
// default drive (0.02 N m) opens against up to 4 N a tail.
constexpr Real kArm = 5e-3;

TEST(JawTorque, JawsOpenAgainstADrapedThreadBelowTheirDrivesMoment) {
  const Real tension = 0.8 * InstrumentDef{}.maxJawTorque / kArm;
  const DrapedOpening r = openUnderDrapedThread(tension, false, InstrumentDef{}.maxJawTorque);
  EXPECT_NEAR(r.jaw, 0.4, 1e-12);
  EXPECT_EQ(r.stalledSteps, 0);
  // Opened, the jaw's back still carries the thread: measured against T a (bending and the
  // tilted jaw are the difference; 10% allowed).
  EXPECT_NEAR(r.moment, tension * kArm, 0.1 * tension * kArm);
  EXPECT_EQ(r.breaks, 0);
}

TEST(JawTorque, JawsStayShutUnderADrapedThreadAboveTheirDrivesMoment) {
  const Real tension = 1.25 * InstrumentDef{}.maxJawTorque / kArm;
  const DrapedOpening r = openUnderDrapedThread(tension, false, InstrumentDef{}.maxJawTorque);
  EXPECT_EQ(r.jaw, 0);
  EXPECT_EQ(r.stalledSteps, 200);  // every step from the command on
  EXPECT_EQ(r.breaks, 0);
}

// The tight wrap: both tails clamped, so the thread cannot give (it starts taut: 0.1% shorter
// than the path it is laid along). Kinematic jaws (no bound on the drive) stretch it round them
// until it breaks (17.4 N); the bounded drive leaves it as it was.
TEST(JawTorque, JawsInsideAWrapThatCannotGiveStayShutInsteadOfBreakingIt) {
  const DrapedOpening bounded = openUnderDrapedThread(0, true, InstrumentDef{}.maxJawTorque);
  EXPECT_EQ(bounded.jaw, 0);
  EXPECT_EQ(bounded.stalledSteps, 200);
  EXPECT_EQ(bounded.breaks, 0);
  EXPECT_LT(bounded.maxTension, bounded.settledTension + 0.01);
  const DrapedOpening kinematic = openUnderDrapedThread(0, true, std::numeric_limits<Real>::infinity());
  EXPECT_GT(kinematic.breaks, 0);
}

}  // namespace
}  // namespace engine
