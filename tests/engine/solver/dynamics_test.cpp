// Dynamic validation: convergence under refinement, long-run stability and energy, rupture,
// determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/solver/thread_fixtures.h"

namespace engine {
namespace {

// The paper's Figure 6: a 12 cm thread pinned at one end (free to rotate), released horizontally
// under gravity.
ThreadDef pendulum(int segments) {
  ThreadDef d;
  d.material = test::vicryl30();
  d.length = 0.12;
  d.segments = segments;
  d.clamps.push_back({0, true, false});
  return d;
}

std::vector<Vec3> tipTrajectory(int segments, const std::vector<Real>& times, Real h = 1e-3) {
  WorldDef w;
  w.timeStep = h;
  World world(w);
  world.createThread(pendulum(segments));
  std::vector<Vec3> tips;
  for (Real t : times) {
    while (world.time() < t - 0.5 * h) {
      const StepReport r = world.step();
      EXPECT_EQ(r.nanCount, 0);
    }
    tips.push_back(world.threads()[0].nodes().back().x);
  }
  return tips;
}

// Spatial convergence at a fixed small time step (h = 0.25 ms, so that backward Euler's own
// error, which at h = 1 ms is of the same size as the spatial one at 80 segments, stays below it).
TEST(Pendulum, TipConvergesUnderRefinement) {
  const std::vector<Real> times = {0.1, 0.2, 0.3};
  const Real h = 2.5e-4;
  const std::vector<Vec3> reference = tipTrajectory(160, times, h);
  Real previous = 1e9;
  for (int segments : {10, 20, 40, 80}) {
    const std::vector<Vec3> tips = tipTrajectory(segments, times, h);
    Real error = 0;
    for (std::size_t k = 0; k < times.size(); ++k) error = std::max(error, (tips[k] - reference[k]).norm());
    std::printf("pendulum %3d segments: max tip error %.3e m\n", segments, error);
    EXPECT_LT(error, previous) << segments << " segments";
    previous = error;
  }
  EXPECT_LT(previous, 5e-5);  // 80 segments: within 0.05 mm of the 160-segment tip
}

// The real 0.25 mm thread at h = 1 ms for 10 s: no NaN, and the total energy never rises above
// its initial value (backward Euler only dissipates; allow 1e-6 of the energy that the fall
// releases, m g L / 2, for round-off).
TEST(Pendulum, RealThreadIsStableForTenSecondsWithoutEnergyGain) {
  WorldDef w;
  World world(w);
  world.createThread(pendulum(40));
  const Real E0 = world.energy().total();
  const Real scale = 0.5 * 0.12 * test::vicryl30().linearDensity() * 0.12 * 9.81;
  Real maxGain = -1e30, maxElongation = 0;
  for (int s = 0; s < 10000; ++s) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0) << "step " << s;
    ASSERT_FALSE(r.diverged);
    ASSERT_FALSE(r.solverFailed);
    maxElongation = std::max(maxElongation, r.maxElongation);
    maxGain = std::max(maxGain, world.energy().total() - E0);
  }
  std::printf("max energy gain %.3e J (scale %.3e J), max elongation %.3e\n", maxGain, scale, maxElongation);
  EXPECT_LT(maxGain, 1e-6 * scale);
  EXPECT_LT(world.energy().total() - E0, -0.5 * scale);  // it swung and lost energy
  EXPECT_LT(maxElongation, 1e-5);  // with post-stabilisation; 1.3e-4 without
}

// A thread hanging from a clamp, its lower end pulled down by an instrument (a driven node) at
// 2 cm/s, with the real axial compliance: the tension rises to the rupture threshold, the thread
// breaks once, at its most loaded (top) segment, and both pieces go slack.
TEST(Rupture, PulledThreadBreaksOnceAtMostLoadedSegment) {
  WorldDef w;
  w.solver.dampingMass = 1.0;
  World world(w);
  ThreadDef d = pendulum(20);
  d.direction = Vec3(0, 0, -1);
  d.compliant = true;
  d.clamps[0].rotation = true;
  d.drives.push_back({-1, {{0.0, Vec3(0, 0, -0.12)}, {1.0, Vec3(0, 0, -0.14)}}});
  world.createThread(d);
  std::vector<BreakEvent> events;
  Real tensionBefore = 0;
  for (int s = 0; s < 1000; ++s) {
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    for (const BreakEvent& e : world.breakEvents()) events.push_back(e);
    if (events.empty()) tensionBefore = r.maxTension;
  }
  ASSERT_EQ(events.size(), 1u);
  const BreakEvent& e = events[0];
  EXPECT_EQ(e.segment, 0);  // the top segment also carries the thread's weight
  EXPECT_GE(e.tension, d.material.ruptureForce);
  EXPECT_LT(e.tension, 1.01 * d.material.ruptureForce);  // it broke as soon as it passed
  EXPECT_GT(tensionBefore, 0.95 * d.material.ruptureForce);
  // Strain at rupture: 17.4 N / E A = 5.1%; the drive reaches it at about t = 0.3 s.
  EXPECT_NEAR(e.time, 0.12 * d.material.ruptureForce / d.material.axialStiffness() / 0.02, 0.05);
  ASSERT_EQ(world.threads().size(), 2u);
  EXPECT_EQ(world.threads()[0].nodeCount() + world.threads()[1].nodeCount(), 21);
  for (const Thread& t : world.threads())
    for (const ThreadSegment& seg : t.segments()) EXPECT_LT(seg.tension, 0.01);
}

// A free straight thread (5 cm, no gravity) spun at 600 rad/s turns 0.6 rad a step, twice the
// turn above which World::advance halves a step. About its own axis the spin is one step, exact
// (a free rigid spin about a principal axis: no strain, no gyroscopic torque); about an axis
// across it, the nodes' axes and the chords turn and the step is subdivided.
TEST(Spin, AboutTheThreadsOwnAxisIsOneStep) {
  const Real h = 1e-3, omega = 600;
  for (const Vec3& axis : {Vec3::UnitX().eval(), Vec3::UnitZ().eval()}) {
    WorldDef def;
    def.timeStep = h;
    def.gravity.setZero();
    World world(def);
    ThreadDef d;
    d.material = test::vicryl30();
    d.length = 0.05;
    d.segments = 20;
    world.createThread(d);
    std::vector<ThreadNode>& nodes = world.threads()[0].nodes();
    const Vec3 centre = 0.5 * (nodes.front().x + nodes.back().x);
    for (ThreadNode& n : nodes) {
      n.w = omega * axis;
      n.v = n.w.cross(n.x - centre);
    }
    const std::vector<ThreadNode> before = nodes;
    const StepReport r = world.step();
    ASSERT_EQ(r.nanCount, 0);
    if (axis.x() == 1) {
      EXPECT_EQ(r.substeps, 1);
      const Quat turn(Eigen::AngleAxis<Real>(omega * h, axis));
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        EXPECT_LT(nodes[i].q.angularDistance(turn * before[i].q), 1e-9) << i;
        EXPECT_LT((nodes[i].x - before[i].x).norm(), 1e-12) << i;
        EXPECT_NEAR(nodes[i].w.x(), omega, 1e-6 * omega) << i;
      }
    } else {
      EXPECT_GT(r.substeps, 1);
    }
  }
}

TEST(Determinism, SameInputsGiveSameStateHash) {
  auto run = [] {
    World world(WorldDef{});
    world.createThread(pendulum(30));
    for (int s = 0; s < 300; ++s) world.step();
    return world.stateHash();
  };
  const std::uint64_t a = run(), b = run();
  EXPECT_EQ(a, b);
  World other(WorldDef{});
  other.createThread(pendulum(30));
  for (int s = 0; s < 299; ++s) other.step();
  EXPECT_NE(other.stateHash(), a);
}

}  // namespace
}  // namespace engine
