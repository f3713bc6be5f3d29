// The XPBD Cosserat rod: finite-difference checks of its constraint Jacobians, a cantilever
// against Euler-Bernoulli (with shear), and the stretch it shows for too few iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/math/so3.h"
#include "engine/thread/initial_shape.h"
#include "engine/xpbd/cosserat_rod.h"
#include "tests/engine/solver/thread_fixtures.h"

namespace engine::xpbd {
namespace {

using test::paperVicryl30;
using test::vicryl30;

Quat randomQuat(int seed) {
  const Vec3 w(std::sin(1.3 * seed + 0.2), std::cos(0.7 * seed + 1.1), std::sin(2.1 * seed + 0.5));
  return expQuat(1.7 * w);
}

// Central differences of f(exp(eps e_k) q) against column k of the analytic Jacobian.
template <class F>
Mat3 rotationDifferences(const Quat& q, F f) {
  const Real eps = 1e-6;
  Mat3 J;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = eps * Vec3::Unit(k);
    J.col(k) = (f(expQuat(e) * q) - f(expQuat(-e) * q)) / (2 * eps);
  }
  return J;
}

TEST(CosseratRodJacobians, StretchShearMatchesFiniteDifferences) {
  const Vec3 x0(0.1, -0.2, 0.3), x1(0.4, 0.1, 0.2);
  for (int seed = 0; seed < 20; ++seed) {
    const Quat q = randomQuat(seed);
    const Mat3 fd = rotationDifferences(q, [&](const Quat& p) { return stretchShearStrain(x0, x1, p, 0.7); });
    EXPECT_LT((fd - stretchShearRotationJacobian(q)).norm(), 1e-8) << "seed " << seed;
  }
}

TEST(CosseratRodJacobians, DarbouxMatchesFiniteDifferencesOnBothSides) {
  const Real l = 0.01;
  for (int seed = 0; seed < 20; ++seed) {
    // Near each other as neighbouring segments are, and some far apart (real part of either sign).
    const Quat q0 = randomQuat(seed);
    const Quat q1 = seed < 10 ? (expQuat(Vec3(0.05, -0.1, 0.08) * (seed + 1)) * q0) : randomQuat(seed + 31);
    const Mat3 J = darbouxJacobian(q0, q1, l);
    const Mat3 fd1 = rotationDifferences(q1, [&](const Quat& p) { return darboux(q0, p, l); });
    const Mat3 fd0 = rotationDifferences(q0, [&](const Quat& p) { return darboux(p, q1, l); });
    const Real scale = 1 / l;
    EXPECT_LT((fd1 - J).norm(), 1e-6 * scale) << "seed " << seed;
    EXPECT_LT((fd0 + J).norm(), 1e-6 * scale) << "seed " << seed;
  }
}

TEST(CosseratRodJacobians, DarbouxOfAUniformBendIsTheCurvature) {
  const Real l = 0.002, kappa = 30;  // 30 1/m about the body z axis
  const Quat q0 = randomQuat(3);
  const Quat q1 = q0 * expQuat(Vec3(0, 0, kappa * l));
  EXPECT_NEAR(darboux(q0, q1, l).z(), 2 / l * std::sin(0.5 * kappa * l), 1e-12);
  EXPECT_NEAR(darboux(q0, q1, l).z(), kappa, 1e-3 * kappa);
}

// A cantilever along +x clamped at its first node, a small tip load P (P L^2 / EI = 0.1) along -z,
// heavily damped until static: the tip deflection tends to P L^3 / (3 EI) + P L / (kappa G A).
// Tolerance 2%: the discrete rod bends at its joints (the clamp's over half a segment), whose
// tip deflection is P l^3 / EI (N^2 / 2 + (N - 1) N (2N - 1) / 6), 0.12% above the continuum at
// N = 20; the rest is what XPBD leaves unconverged. It converges only with tiny substeps: the
// segment rotations are 4 l^2 / r^2 = 44 times more mobile than the nodes and stiff shear and
// bending fight over them (measured: 1 ms in 20 substeps of 100 sweeps gives 8 times the
// deflection; 500 substeps of 20 sweeps, settled for 0.6 s, are within 0.03%). Here 400 x 10
// for 60 ms (a short test): 1.3% measured, the thread not quite at rest yet.
TEST(CosseratRod, CantileverTipMatchesEulerBernoulliWithManyIterations) {
  const Material m = paperVicryl30();
  const Real L = 0.05, EI = m.bendingStiffness();
  const Real P = 0.1 * EI / (L * L);
  const Real expected = P * L * L * L / (3 * EI) + P * L / (m.shearCoefficient() * m.shearModulus() * m.area());
  ThreadDef d;
  d.material = m;
  d.length = L;
  d.segments = 20;
  d.clamps.push_back({0, true, true});
  d.loads.push_back({-1, Vec3(0, 0, -P), Vec3::Zero(), 0.02});
  RodSettings s;
  s.iterations = 10;
  s.substeps = 400;
  s.contacts = s.selfContact = false;
  CosseratRod rod(d, s);
  WorldDef w;
  w.gravity.setZero();
  w.solver.dampingMass = 200;
  w.timeStep = 1e-3;
  for (int k = 0; k < 60; ++k) ASSERT_EQ(rod.step(w, {}).nanCount, 0);
  const Real tip = -rod.positions().back().z();
  std::printf("xpbd cantilever: tip %.5e m, Euler-Bernoulli + shear %.5e m (%.2f%%)\n", tip, expected,
              100 * (tip / expected - 1));
  EXPECT_NEAR(tip, expected, 0.02 * expected);
}

// The real thread (12 cm, 40 segments) hanging from a clamp for `steps` of h = 1 ms with mass
// damping, optionally pulled at its free end by F (ramped over 0.2 s). Returns the elongation
// of the chord length, NaN when a step failed.
Real hangingElongation(int iterations, int substeps, Real F, int steps) {
  ThreadDef d;
  d.material = vicryl30();
  d.length = 0.12;
  d.segments = 40;
  d.direction = Vec3(0, 0, -1);
  d.clamps.push_back({0, true, true});
  if (F > 0) d.loads.push_back({-1, Vec3(0, 0, -F), Vec3::Zero(), 0.2});
  RodSettings s;
  s.iterations = iterations;
  s.substeps = substeps;
  CosseratRod rod(d, s);
  WorldDef w;
  w.solver.dampingMass = 1.0;
  for (int k = 0; k < steps; ++k) {
    const StepReport r = rod.step(w, {});
    if (r.nanCount > 0 || r.diverged) return NAN;
  }
  return rod.totalLength() / d.length - 1;
}

// Under its own weight the converged strain is at most m g / (E A) = 2.6e-7; Gauss-Seidel
// sweeps carry the tension up the chain one segment per sweep, so a steady XPBD thread stays
// stretched by what the sweeps leave (measured after 0.3 s: 5: 0.56, 20: 3.1e-3, 100: 5.8e-4,
// 500: 8.4e-5).
TEST(CosseratRod, HangingStretchFallsWithIterationCount) {
  Real previous = 1e9;
  for (int iterations : {5, 20, 100, 500}) {
    const Real e = hangingElongation(iterations, 1, 0, 300);
    std::printf("xpbd hanging real thread, %3d iterations: elongation %.3e\n", iterations, e);
    ASSERT_TRUE(std::isfinite(e));
    EXPECT_LT(e, 0.5 * previous) << iterations << " iterations";
    previous = e;
  }
  EXPECT_LT(previous, 2e-4);
  EXPECT_GT(previous, 1e-5);  // still more than 40 times the physical strain
}

// The 15 N load on the 0.11 mg end node asks the constraints to take back h^2 F / m = 136 m of
// predicted motion in the first full-load step: at h = 1 ms no sweep count we can afford holds
// it (100 sweeps and 20 substeps of 5 both blow up); the beam method keeps it under 1e-4.
TEST(CosseratRod, FifteenNewtonStretchDivergesAtOneMillisecond) {
  for (auto [iterations, substeps] : {std::pair{100, 1}, std::pair{5, 20}}) {
    const Real e = hangingElongation(iterations, substeps, 15, 1000);
    std::printf("xpbd 15 N stretch, %d iterations x %d substeps: elongation %.3e\n", iterations, substeps, e);
    EXPECT_TRUE(!std::isfinite(e) || e > 1) << iterations << " x " << substeps;
  }
}

// Contacts: a rod (the paper's set, collision radius 0.2 mm) dropped flat from 1 mm onto a plane
// comes to rest on it, its centreline no deeper than 2% of the radius below r.
TEST(CosseratRod, RestsOnAPlane) {
  ThreadDef d;
  d.material = paperVicryl30();
  d.length = 0.05;
  d.segments = 25;
  d.start = Vec3(0, 0, 1e-3);
  RodSettings s;
  s.iterations = 5;
  s.substeps = 10;
  CosseratRod rod(d, s);
  Shape plane;
  plane.type = ShapeType::Plane;
  plane.friction = 0.3;
  WorldDef w;
  w.solver.dampingMass = 5;
  Real deepest = 0;
  for (int k = 0; k < 300; ++k) deepest = std::max(deepest, rod.step(w, {plane}).maxShapePenetration);
  const Real r = 0.5 * d.material.collisionDiameter;
  for (const Vec3& x : rod.positions()) EXPECT_NEAR(x.z(), r, 0.02 * r);
  EXPECT_LT(deepest, 0.02 * r);
}

// Self contact: a helix whose turns overlap (pitch 0.3 mm, collision diameter 0.4 mm) is pushed
// apart by the segment-segment constraints in one step (the straight rest shape then unwinds the
// helix slowly); without them the turns still interpenetrate after that step.
Real closestTurnDistance(bool selfContact) {
  ThreadDef d;
  d.material = paperVicryl30();
  d.segments = 60;
  d.length = 2 * std::hypot(2 * kPi * 3e-3, 0.3e-3);
  d.centerline = helixCenterline(3e-3 * Vec3::UnitZ().unitOrthogonal(), Vec3::UnitZ(), 3e-3, 0.3e-3, 1.01 * d.length);
  RodSettings s;
  s.iterations = 10;
  s.selfContact = selfContact;
  CosseratRod rod(d, s);
  WorldDef w;
  w.gravity.setZero();
  w.solver.dampingMass = 50;
  rod.step(w, {});
  // Nodes a turn apart (30 segments) and their neighbours.
  Real closest = 1e9;
  const auto& x = rod.positions();
  for (int i = 0; i < rod.nodeCount(); ++i)
    for (int j = i + 25; j < std::min(i + 36, rod.nodeCount()); ++j) closest = std::min(closest, (x[i] - x[j]).norm());
  return closest;
}

TEST(CosseratRod, SelfContactSeparatesOverlappingTurns) {
  const Real D = paperVicryl30().collisionDiameter;
  const Real with = closestTurnDistance(true), without = closestTurnDistance(false);
  std::printf("xpbd self contact: closest turns %.3e m with contacts, %.3e m without (diameter %.1e m)\n", with,
              without, D);
  EXPECT_GT(with, 0.98 * D);
  EXPECT_LT(without, 0.9 * D);
}

}  // namespace
}  // namespace engine::xpbd
