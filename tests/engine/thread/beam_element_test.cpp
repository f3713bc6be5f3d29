#include "engine/thread/beam_element.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <vector>

#include "tests/engine/thread/element_fixtures.h"

namespace engine {
namespace {

Material rod() {
  Material m;
  m.diameter = 2e-3;
  m.youngModulus = 3e9;
  m.poissonRatio = 0.35;
  return m;
}

// Rigid-body modes of an element of length l along x, centred at the origin.
Eigen::Matrix<Real, 12, 6> rigidModes(Real l) {
  Eigen::Matrix<Real, 12, 6> modes = Eigen::Matrix<Real, 12, 6>::Zero();
  for (int d = 0; d < 3; ++d) modes(d, d) = modes(6 + d, d) = 1;
  const Vec3 x0(-l / 2, 0, 0), x1(l / 2, 0, 0);
  for (int d = 0; d < 3; ++d) {
    const Vec3 w = Vec3::Unit(d);
    modes.col(3 + d).segment<3>(0) = w.cross(x0);
    modes.col(3 + d).segment<3>(3) = w;
    modes.col(3 + d).segment<3>(6) = w.cross(x1);
    modes.col(3 + d).segment<3>(9) = w;
  }
  return modes;
}

TEST(TimoshenkoStiffness, SymmetricWithRigidModesInItsNullSpace) {
  const Real l = 4e-3;
  const Mat12 K = timoshenkoStiffness(rod(), l, true);
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_LT((K * rigidModes(l)).norm(), 1e-12 * K.norm() * l);
  Eigen::SelfAdjointEigenSolver<Mat12> eig(K);
  EXPECT_GT(eig.eigenvalues()(6), 1e-9 * eig.eigenvalues()(11));  // exactly six zero modes
}

// One element, clamped at node 0, loaded at node 1: the Timoshenko element is exact for a tip
// load, deflection P l^3 / (3 E I) + P l / (kappa G A), axial P l / (E A), twist T l / (G J).
TEST(TimoshenkoStiffness, SingleElementCantileverIsExact) {
  Material m = rod();
  const Real l = 4e-3;  // l / r = 4: shear adds 14% to the deflection
  const Mat12 K = timoshenkoStiffness(m, l, true);
  const Mat6 K11 = K.bottomRightCorner<6, 6>();
  const Vec6 u = K11.ldlt().solve((Vec6() << 1, 1, 1, 1, 0, 0).finished());
  const Real EI = m.bendingStiffness(), kGA = m.shearCoefficient() * m.shearModulus() * m.area();
  const Real deflection = l * l * l / (3 * EI) + l / kGA;
  EXPECT_NEAR(u(0), l / m.axialStiffness(), 1e-12 * u(0));
  EXPECT_NEAR(u(1), deflection, 1e-12 * deflection);
  EXPECT_NEAR(u(2), deflection, 1e-12 * deflection);
  EXPECT_NEAR(u(3), l / (m.shearModulus() * m.polarMoment()), 1e-9 * u(3));
  EXPECT_GT(l / kGA, 0.1 * deflection);  // the shear term really is exercised
  EXPECT_EQ(timoshenkoStiffness(m, l, false)(0, 0), 0);
}

TEST(CorotationalElement, ForcesAreFrameIndifferent) {
  std::mt19937 rng(21);
  const Material m = rod();
  const Real l = 4e-3;
  const BeamElement e = BeamElement::make(m, {Vec3::Zero(), Mat3::Identity()}, {Vec3(l, 0, 0), Mat3::Identity()}, l, true);
  for (int trial = 0; trial < 20; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 0.05, 0.2);
    const Mat3 Q = expSO3(test::randomVec(rng, 3.0));
    const Vec3 shift = test::randomVec(rng, 1.0);
    const ElementForces a = elementForces(e, n0, n1);
    const ElementForces b = elementForces(e, {Q * n0.x + shift, Q * n0.R}, {Q * n1.x + shift, Q * n1.R});
    EXPECT_NEAR(a.energy, b.energy, 1e-9 * a.energy);
    for (int k = 0; k < 4; ++k)
      EXPECT_LT((Q * a.force.segment<3>(3 * k) - b.force.segment<3>(3 * k)).norm(), 1e-9 * a.force.norm());
  }
}

// The fast world-frame stiffness (a I + b t t^T + c [t]x per block) equals R_F K_e R_F^T.
TEST(CorotationalElement, AxisymmetricStiffnessEqualsFullTransform) {
  std::mt19937 rng(26);
  const Real l = 4e-3;
  BeamElement fast = BeamElement::make(rod(), {Vec3::Zero(), Mat3::Identity()}, {Vec3(l, 0, 0), Mat3::Identity()}, l, true);
  ASSERT_TRUE(fast.axisymmetric);
  BeamElement full = fast;
  full.axisymmetric = false;
  for (int trial = 0; trial < 10; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 0.1, 0.3);
    const Mat12 a = elementForces(fast, n0, n1).stiffness, b = elementForces(full, n0, n1).stiffness;
    EXPECT_LT((a - b).norm(), 1e-12 * b.norm());
  }
}

TEST(CorotationalElement, RestConfigurationIsStressFreeInAnyPose) {
  std::mt19937 rng(22);
  const Real l = 4e-3;
  const BeamElement e = BeamElement::make(rod(), {Vec3::Zero(), Mat3::Identity()}, {Vec3(l, 0, 0), Mat3::Identity()}, l, true);
  for (int trial = 0; trial < 20; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 0, 0);
    const ElementForces f = elementForces(e, n0, n1);
    EXPECT_LT(f.force.norm(), 1e-6);
    EXPECT_LT(f.energy, 1e-15);
  }
}

// Relative difference between the tangent stiffness and central differences of the forces.
Real tangentError(const BeamElement& e, const NodeFrame& n0, const NodeFrame& n1) {
  const Real h = 1e-8;
  const Mat12 K = elementForces(e, n0, n1).stiffness;
  Mat12 fd;
  for (int k = 0; k < 12; ++k) {
    const auto [a0, a1] = test::perturbed(n0, n1, k, h);
    const auto [b0, b1] = test::perturbed(n0, n1, k, -h);
    fd.col(k) = -(elementForces(e, a0, a1).force - elementForces(e, b0, b1).force) / (2 * h);
  }
  return (K - fd).norm() / K.norm();
}

// At the stress-free state in any pose the corotational tangent R K_e R^T is the exact derivative
// of the forces (the frame's own motion is a rigid mode, which K_e annihilates).
TEST(CorotationalElement, TangentStiffnessMatchesFiniteDifferencesAtRest) {
  std::mt19937 rng(23);
  const Real l = 4e-3;
  const BeamElement e = BeamElement::make(rod(), {Vec3::Zero(), Mat3::Identity()}, {Vec3(l, 0, 0), Mat3::Identity()}, l, true);
  for (int trial = 0; trial < 20; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 0, 0);
    EXPECT_LT(tangentError(e, n0, n1), 1e-5);
  }
}

// Away from rest the tangent omits the geometric stiffness (the derivative of the frame), whose
// size relative to K_e is that of the local deformation: the difference must shrink linearly
// with it (a tenth for each tenth of the deformation; "size" bounds each of the 12 perturbation
// components, so the deformation itself is up to about 4 size). A wrong block, sign or
// transformation would leave an O(1) difference that does not shrink.
TEST(CorotationalElement, TangentStiffnessErrorIsFirstOrderInTheDeformation) {
  const Real l = 4e-3;
  const BeamElement e = BeamElement::make(rod(), {Vec3::Zero(), Mat3::Identity()}, {Vec3(l, 0, 0), Mat3::Identity()}, l, true);
  std::vector<Real> worst;
  for (Real size : {1e-2, 1e-3, 1e-4}) {
    std::mt19937 rng(24);
    Real w = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const auto [n0, n1] = test::randomSegment(rng, l, size, size);
      w = std::max(w, tangentError(e, n0, n1));
    }
    EXPECT_LT(w, 5.0 * size) << "deformation " << size;
    worst.push_back(w);
  }
  EXPECT_LT(worst[1] / worst[0], 0.15);
  EXPECT_LT(worst[2] / worst[1], 0.15);
}

// The forces are minus the gradient of the element energy to the same order.
TEST(CorotationalElement, ForceIsEnergyGradientForSmallDeformations) {
  std::mt19937 rng(25);
  const Real l = 4e-3, h = 1e-9;
  const BeamElement e = BeamElement::make(rod(), {Vec3::Zero(), Mat3::Identity()}, {Vec3(l, 0, 0), Mat3::Identity()}, l, true);
  for (int trial = 0; trial < 20; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 1e-3, 1e-3);
    const Vec12 f = elementForces(e, n0, n1).force;
    Vec12 fd;
    for (int k = 0; k < 12; ++k) {
      const auto [a0, a1] = test::perturbed(n0, n1, k, h);
      const auto [b0, b1] = test::perturbed(n0, n1, k, -h);
      fd(k) = -(elementForces(e, a0, a1).energy - elementForces(e, b0, b1).energy) / (2 * h);
    }
    EXPECT_LT((f - fd).norm(), 1e-2 * f.norm());
  }
}

}  // namespace
}  // namespace engine
