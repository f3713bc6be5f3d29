#include "engine/math/bezier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace engine {
namespace {

CubicBezier randomCurve(std::mt19937& rng) {
  std::uniform_real_distribution<Real> d(-1, 1);
  CubicBezier c;
  for (Vec3& p : c.p) p = Vec3(d(rng), d(rng), d(rng));
  return c;
}

TEST(GaussLegendre, IntegratesPolynomialsUpToDegreeSevenExactly) {
  for (int k = 0; k <= 7; ++k) {
    Real sum = 0;
    for (int i = 0; i < 4; ++i) sum += GaussLegendre4::kWeights[i] * std::pow(GaussLegendre4::kNodes[i], k);
    EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-15) << "degree " << k;
  }
}

TEST(Bezier, BernsteinPartitionOfUnityAndEndpoints) {
  const CubicBezier c{{Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, 2, 1), Vec3(4, 0, 1)}};
  EXPECT_LT((c.position(0) - c.p[0]).norm(), 1e-15);
  EXPECT_LT((c.position(1) - c.p[3]).norm(), 1e-15);
  EXPECT_LT((c.tangent(0) - 3 * (c.p[1] - c.p[0])).norm(), 1e-14);
  EXPECT_LT((c.tangent(1) - 3 * (c.p[3] - c.p[2])).norm(), 1e-14);
  const auto b = bernstein(0.37);
  EXPECT_NEAR(b[0] + b[1] + b[2] + b[3], 1, 1e-15);
}

TEST(Bezier, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(4);
  const Real e = 1e-6;
  for (int i = 0; i < 20; ++i) {
    const CubicBezier c = randomCurve(rng);
    for (Real u : {0.05, 0.3, 0.5, 0.81}) {
      const Vec3 d1 = (c.position(u + e) - c.position(u - e)) / (2 * e);
      const Vec3 d2 = (c.tangent(u + e) - c.tangent(u - e)) / (2 * e);
      EXPECT_LT((d1 - c.tangent(u)).norm(), 1e-8);
      EXPECT_LT((d2 - c.secondDerivative(u)).norm(), 1e-7);
    }
  }
}

TEST(Bezier, LengthOfStraightCurveIsChord) {
  const CubicBezier c{{Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.25, 0, 0), Vec3(0.3, 0, 0)}};
  EXPECT_NEAR(c.length(), 0.3, 1e-15);
}

TEST(Bezier, LengthOfQuarterCircleApproximation) {
  // The standard cubic approximation of a unit quarter circle (k = 0.5523) has arc length
  // 1.5708 within 3e-4 of pi/2; the 4-point quadrature of its smooth speed is much tighter than
  // that, so compare against a dense trapezoid sum instead.
  const Real k = 4.0 / 3.0 * (std::sqrt(2.0) - 1);
  const CubicBezier c{{Vec3(1, 0, 0), Vec3(1, k, 0), Vec3(k, 1, 0), Vec3(0, 1, 0)}};
  Real dense = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) dense += (c.position((i + 1.0) / n) - c.position(Real(i) / n)).norm();
  EXPECT_NEAR(c.length(), dense, 2e-6);
  EXPECT_NEAR(c.length(), kPi / 2, 5e-4);
}

TEST(Bezier, LengthGradientMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  const Real e = 1e-7;
  for (int trial = 0; trial < 50; ++trial) {
    CubicBezier c = randomCurve(rng);
    const auto g = c.lengthGradient();
    std::array<Vec3, 4> again;
    EXPECT_NEAR(c.lengthWithGradient(again), c.length(), 1e-15);
    for (int i = 0; i < 4; ++i) {
      for (int d = 0; d < 3; ++d) {
        CubicBezier plus = c, minus = c;
        plus.p[i](d) += e;
        minus.p[i](d) -= e;
        const Real fd = (plus.length() - minus.length()) / (2 * e);
        EXPECT_NEAR(g[i](d), fd, 1e-7) << "point " << i << " dof " << d;
      }
    }
  }
}

}  // namespace
}  // namespace engine
