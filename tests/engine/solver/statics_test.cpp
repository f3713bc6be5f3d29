// Static validation against analytic solutions: cantilever (Timoshenko and elastica), torsion,
// axial stretch with and without the length constraint.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/math/so3.h"
#include "tests/engine/solver/thread_fixtures.h"

namespace engine {
namespace {

using test::relax;

Vec3 tipUnderLoad(const Material& m, Real L, int segments, Real P, Real h = 1e-2) {
  World world(test::quasiStatic(h));
  ThreadDef d = test::cantilever(m, L, segments);
  d.loads.push_back({-1, Vec3(0, 0, -P), Vec3::Zero(), 0});
  world.createThread(d);
  EXPECT_GT(relax(world), 0) << "no static equilibrium";
  return world.threads()[0].nodes().back().x;
}

// Small load: tip deflection P L^3 / (3 E I) + P L / (kappa G A) (data/reference/analytic.md).
void expectTimoshenkoTip(const Material& m, Real L, Real alpha) {
  const Real EI = m.bendingStiffness();
  const Real P = alpha * EI / (L * L);
  const Real expected = P * L * L * L / (3 * EI) + P * L / (m.shearCoefficient() * m.shearModulus() * m.area());
  for (int segments : {4, 8, 16, 32, 64}) {
    const Vec3 tip = tipUnderLoad(m, L, segments, P);
    EXPECT_NEAR(-tip.z(), expected, 0.01 * expected) << m.name << ", " << segments << " segments";
  }
}

TEST(Cantilever, SmallLoadMatchesTimoshenkoForAnySegmentCount) {
  expectTimoshenkoTip(test::vicryl30(), 0.05, 0.01);
}

// A stubby rod (L / r = 8) where shear adds 3.5% to the deflection, so that a missing or wrong
// shear term fails the 1% tolerance.
TEST(Cantilever, SmallLoadOnStubbyRodIncludesShear) {
  Material m = test::vicryl30();
  m.name = "stubby";
  m.diameter = 2e-3;
  const Real L = 8e-3;
  const Real shearShare = 3 * m.bendingStiffness() / (m.shearCoefficient() * m.shearModulus() * m.area() * L * L);
  ASSERT_GT(shearShare, 0.03);
  expectTimoshenkoTip(m, L, 0.01);
}

// Large load, alpha = P L^2 / (E I) = 1, 2, 5: the elastica tip (Bisshopp and Drucker 1945,
// data/reference/analytic.md) within 1% of L.
TEST(Cantilever, LargeLoadMatchesElastica) {
  struct Case { Real alpha, x, y; };
  const Case cases[] = {{1, 0.94357, 0.30172}, {2, 0.83936, 0.49346}, {5, 0.61237, 0.71379}};
  const Material m = test::vicryl30();
  const Real L = 0.05;
  for (const Case& c : cases) {
    for (int segments : {20, 40}) {
      const Vec3 tip = tipUnderLoad(m, L, segments, c.alpha * m.bendingStiffness() / (L * L));
      EXPECT_NEAR(tip.x() / L, c.x, 0.01) << "alpha " << c.alpha << ", " << segments << " segments";
      EXPECT_NEAR(-tip.z() / L, c.y, 0.01) << "alpha " << c.alpha << ", " << segments << " segments";
    }
  }
}

// Twist angle T L / (G J), small and large (1 rad, below Greenhill's buckling torque).
TEST(Torsion, TwistAngleMatchesAnalytic) {
  const Material m = test::vicryl30();
  const Real L = 0.05;
  const Real GJ = m.shearModulus() * m.polarMoment();
  for (Real angle : {5e-3, 1.0}) {
    for (int segments : {1, 10, 40}) {
      World world(test::quasiStatic());
      ThreadDef d = test::cantilever(m, L, segments);
      d.loads.push_back({-1, Vec3::Zero(), Vec3(angle * GJ / L, 0, 0), 0});
      world.createThread(d);
      ASSERT_GT(relax(world), 0);
      const Thread& t = world.threads()[0];
      const Vec3 twist = logQuat(t.nodes().back().q * t.nodes().front().q.conjugate());
      EXPECT_NEAR(twist.x(), angle, 0.01 * angle) << segments << " segments";
      EXPECT_LT(twist.tail<2>().norm(), 1e-3 * angle);
    }
  }
}

struct StretchResult {
  Real elongation;     // (total length - L) / L
  Real maxElongation;  // max over segments
  Real tension;        // tension of the bottom segment
};

// A 12 cm thread hanging from a clamp, pulled down at its free end by F (ramped over 0.2 s),
// simulated for 1 s with h = 1 ms: the "stretch" validation scenes.
StretchResult stretch(Real F, LengthConstraintKind kind, bool compliant,
                      ConstraintSolver method = ConstraintSolver::Direct) {
  WorldDef w;
  w.solver.method = method;
  w.solver.dampingMass = 1.0;
  World world(w);
  ThreadDef d;
  d.material = test::vicryl30();
  d.length = 0.12;
  d.segments = 40;
  d.direction = Vec3(0, 0, -1);
  d.lengthConstraint = kind;
  d.compliant = compliant;
  d.clamps.push_back({0, true, true});
  d.loads.push_back({-1, Vec3(0, 0, -F), Vec3::Zero(), 0.2});
  world.createThread(d);
  StepReport r;
  for (int s = 0; s < 1000; ++s) {
    r = world.step();
    EXPECT_EQ(r.nanCount, 0);
    EXPECT_FALSE(r.solverFailed);
  }
  const Thread& t = world.threads()[0];
  return {test::totalLength(t) / d.length - 1, r.maxElongation, t.segments().back().tension};
}

TEST(Stretch, RigidLengthConstraintIsInextensible) {
  for (Real F : {5.0, 15.0}) {
    const StretchResult r = stretch(F, LengthConstraintKind::Bezier, false);
    EXPECT_LT(r.maxElongation, 1e-4) << F << " N";
    EXPECT_LT(std::abs(r.elongation), 1e-4) << F << " N";
    EXPECT_NEAR(r.tension, F, 1e-3 * F);
  }
}

// Compliance C = L / (E A): the steady elongation is F / (E A) (data/reference/analytic.md:
// 1.455e-2 at 5 N, 4.366e-2 at 15 N for vicryl 3-0).
TEST(Stretch, CompliantConstraintGivesRealAxialStrain) {
  const Real EA = test::vicryl30().axialStiffness();
  EXPECT_NEAR(5 / EA, 1.455e-2, 1e-5);
  for (Real F : {5.0, 15.0}) {
    const StretchResult r = stretch(F, LengthConstraintKind::Bezier, true);
    EXPECT_NEAR(r.elongation, F / EA, 0.02 * F / EA) << F << " N";
  }
}

TEST(Stretch, WithoutLengthConstraintTheBeamStretchesAsEA) {
  const Real EA = test::vicryl30().axialStiffness();
  for (Real F : {5.0, 15.0}) {
    const StretchResult r = stretch(F, LengthConstraintKind::None, false);
    EXPECT_NEAR(r.elongation, F / EA, 0.05 * F / EA) << F << " N";
  }
}

// The paper's Gauss-Seidel on W reaches the direct solution on a short chain given enough
// sweeps...
TEST(Stretch, GaussSeidelConvergesToDirectSolveOnShortChain) {
  auto run = [](ConstraintSolver method) {
    WorldDef w;
    w.solver.method = method;
    w.solver.maxIterations = 100000;
    w.solver.tolerance = 1e-12;
    World world(w);
    ThreadDef d = test::cantilever(test::paperVicryl30(), 0.02, 4);
    d.direction = Vec3(0, 0, -1);
    d.compliant = true;
    d.loads.push_back({-1, Vec3(0, 0, -5), Vec3::Zero(), 0});
    world.createThread(d);
    for (int s = 0; s < 20; ++s) world.step();
    return world.threads()[0];
  };
  const Thread direct = run(ConstraintSolver::Direct), gs = run(ConstraintSolver::GaussSeidel);
  for (int i = 0; i < direct.segmentCount(); ++i)
    EXPECT_NEAR(gs.segments()[i].tension, direct.segments()[i].tension, 1e-6 * 5) << "segment " << i;
  EXPECT_LT((gs.nodes().back().x - direct.nodes().back().x).norm(), 1e-9);
}

// ...but on the 40-segment real thread a budget of 200 sweeps leaves it stretched by percents in
// the very first step, where the direct solve keeps it to round-off: tension has to travel the
// whole chain, one constraint per sweep. This is why the direct solve is the default.
TEST(Stretch, GaussSeidelBudgetIsNotEnoughForLongChains) {
  auto firstStep = [](ConstraintSolver method) {
    WorldDef w;
    w.solver.method = method;
    w.solver.maxIterations = 200;
    World world(w);
    ThreadDef d = test::cantilever(test::vicryl30(), 0.12, 40);
    d.direction = Vec3(0, 0, -1);
    d.loads.push_back({-1, Vec3(0, 0, -5), Vec3::Zero(), 0});
    world.createThread(d);
    return world.step();
  };
  const StepReport direct = firstStep(ConstraintSolver::Direct);
  const StepReport gs = firstStep(ConstraintSolver::GaussSeidel);
  EXPECT_LT(direct.maxElongation, 1e-8);
  EXPECT_EQ(gs.iterations, 200);
  EXPECT_GT(gs.maxElongation, 1e-2);
}

}  // namespace
}  // namespace engine
