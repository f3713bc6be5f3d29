#include "engine/thread/length_constraint.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "tests/engine/thread/element_fixtures.h"

namespace engine {
namespace {

Mat12 lengthCurvature(const NodeFrame& n0, const NodeFrame& n1, Real l) {
  Mat12 K;
  lengthConstraint(n0, n1, l, &K);
  return K;
}

Mat12 chordCurvature(const NodeFrame& n0, const NodeFrame& n1) {
  Mat12 K;
  chordConstraint(n0, n1, &K);
  return K;
}

// The full 1x12 Jacobian of eq. 13 against central differences of the Bezier length, over node
// positions and (left) rotation increments, on bent and twisted segments.
TEST(LengthConstraint, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  const Real l = 3e-3, e = 1e-8;
  for (int trial = 0; trial < 200; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 0.2, 0.6);
    const LengthConstraintRow row = lengthConstraint(n0, n1, l);
    for (int k = 0; k < 12; ++k) {
      const auto [a0, a1] = test::perturbed(n0, n1, k, e);
      const auto [b0, b1] = test::perturbed(n0, n1, k, -e);
      const Real fd = (lengthConstraint(a0, a1, l).length - lengthConstraint(b0, b1, l).length) / (2 * e);
      // Rotation columns scale with l: compare both against |H| ~ 1.
      EXPECT_NEAR(row.H(k), fd, 1e-6) << "trial " << trial << " dof " << k;
    }
  }
}

TEST(LengthConstraint, StraightSegmentHasChordLengthAndAxialJacobian) {
  const Real l = 2e-3;
  const NodeFrame n0{Vec3::Zero(), Mat3::Identity()};
  const NodeFrame n1{Vec3(1.01 * l, 0, 0), Mat3::Identity()};
  const LengthConstraintRow row = lengthConstraint(n0, n1, l);
  EXPECT_NEAR(row.length, 1.01 * l, 1e-15);
  Row12 expected = Row12::Zero();
  expected(0) = -1;
  expected(6) = 1;
  EXPECT_LT((row.H - expected).norm(), 1e-12);
}

// On straight segments (stretched or not, any pose) the curvature is the whole Hessian of the
// length: compare with central differences of the Jacobian. On bent ones it stays positive
// semi-definite.
TEST(LengthConstraint, CurvatureMatchesFiniteDifferenceOfJacobianOnStraightSegments) {
  std::mt19937 rng(13);
  const Real l = 3e-3, e = 1e-7;
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 R = expSO3(test::randomVec(rng, 3.0));
    const NodeFrame n0{test::randomVec(rng, 0.1), R};
    const NodeFrame n1{n0.x + (1 + 0.01 * trial) * l * R.col(0), R};
    const Mat12 K = lengthCurvature(n0, n1, l);
    Mat12 fd;
    for (int k = 0; k < 12; ++k) {
      const auto [a0, a1] = test::perturbed(n0, n1, k, e);
      const auto [b0, b1] = test::perturbed(n0, n1, k, -e);
      fd.row(k) = (lengthConstraint(a0, a1, l).H - lengthConstraint(b0, b1, l).H) / (2 * e);
    }
    EXPECT_LT((K - fd).norm(), 1e-5 * K.norm()) << "trial " << trial;
  }
  for (int trial = 0; trial < 20; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, l, 0.2, 0.6);
    Eigen::SelfAdjointEigenSolver<Mat12> eig(lengthCurvature(n0, n1, l));
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12 * eig.eigenvalues().maxCoeff());
  }
}

TEST(LengthConstraint, ChordCurvatureMatchesFiniteDifferenceOfJacobian) {
  std::mt19937 rng(14);
  const Real e = 1e-8;
  const auto [n0, n1] = test::randomSegment(rng, 1e-2, 0.3, 0.5);
  const Mat12 K = chordCurvature(n0, n1);
  for (int k = 0; k < 12; ++k) {
    const auto [a0, a1] = test::perturbed(n0, n1, k, e);
    const auto [b0, b1] = test::perturbed(n0, n1, k, -e);
    const Row12 fd = (chordConstraint(a0, a1).H - chordConstraint(b0, b1).H) / (2 * e);
    EXPECT_LT((K.row(k) - fd).norm(), 1e-5 * K.norm()) << "dof " << k;
  }
}

TEST(LengthConstraint, ChordJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(12);
  const Real e = 1e-8;
  for (int trial = 0; trial < 20; ++trial) {
    const auto [n0, n1] = test::randomSegment(rng, 1e-2, 0.3, 0.5);
    const Row12 H = chordConstraint(n0, n1).H;
    for (int k = 0; k < 12; ++k) {
      const auto [a0, a1] = test::perturbed(n0, n1, k, e);
      const auto [b0, b1] = test::perturbed(n0, n1, k, -e);
      EXPECT_NEAR(H(k), (chordConstraint(a0, a1).length - chordConstraint(b0, b1).length) / (2 * e), 1e-6);
    }
  }
}

}  // namespace
}  // namespace engine
