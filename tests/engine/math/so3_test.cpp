#include "engine/math/so3.h"

#include <gtest/gtest.h>

#include <random>

namespace engine {
namespace {

Vec3 randomVector(std::mt19937& rng, Real scale) {
  std::uniform_real_distribution<Real> d(-scale, scale);
  return Vec3(d(rng), d(rng), d(rng));
}

TEST(So3, SkewIsCrossProduct) {
  const Vec3 a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(So3, ExpMatchesAngleAxis) {
  std::mt19937 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vec3 w = randomVector(rng, 3.0);
    const Mat3 expected = Eigen::AngleAxis<Real>(w.norm(), w.normalized()).toRotationMatrix();
    EXPECT_LT((expSO3(w) - expected).norm(), 1e-13);
    EXPECT_LT((expQuat(w).toRotationMatrix() - expected).norm(), 1e-13);
  }
}

TEST(So3, LogInvertsExpIncludingSmallAndLargeAngles) {
  std::mt19937 rng(2);
  for (Real scale : {1e-9, 1e-4, 0.5, 1.5}) {
    for (int i = 0; i < 50; ++i) {
      Vec3 w = randomVector(rng, scale);
      if (w.norm() > 3.1) w *= 3.1 / w.norm();
      EXPECT_LT((logSO3(expSO3(w)) - w).norm(), 1e-12 * std::max<Real>(1, w.norm())) << w.transpose();
    }
  }
}

TEST(So3, ExpDerivativeIsSkewAtIdentity) {
  // d/de exp(e a) at e = 0 is [a]x.
  const Vec3 a(0.2, -0.5, 0.9);
  const Real e = 1e-6;
  const Mat3 fd = (expSO3(e * a) - expSO3(-e * a)) / (2 * e);
  EXPECT_LT((fd - skew(a)).norm(), 1e-9);
}

TEST(So3, InterpolationIsHalfwayGeodesic) {
  const Mat3 R0 = expSO3(Vec3(0.1, 0.2, -0.3));
  const Vec3 rel(0.4, -0.8, 0.2);
  const Mat3 R1 = R0 * expSO3(rel);
  EXPECT_LT((interpolateRotation(R0, R1, 0.5) - R0 * expSO3(0.5 * rel)).norm(), 1e-13);
  EXPECT_LT((interpolateRotation(R0, R1, 0.0) - R0).norm(), 1e-13);
  EXPECT_LT((interpolateRotation(R0, R1, 1.0) - R1).norm(), 1e-13);
}

TEST(So3, AlignRotationIsMinimal) {
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = randomVector(rng, 1).normalized(), b = randomVector(rng, 1).normalized();
    const Mat3 R = alignRotation(a, b);
    EXPECT_LT((R * a - b).norm(), 1e-12);
    EXPECT_LT((R * a.cross(b).normalized() - a.cross(b).normalized()).norm(), 1e-12);  // axis fixed
    EXPECT_NEAR(R.determinant(), 1, 1e-12);
  }
  const Vec3 x = Vec3::UnitX();
  EXPECT_LT((alignRotation(x, -x) * x + x).norm(), 1e-12);
}

}  // namespace
}  // namespace engine
