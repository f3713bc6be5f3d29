#include "engine/collision/closest_point.h"

#include <gtest/gtest.h>

#include <random>

namespace engine {
namespace {

Vec3 randomVec(std::mt19937& rng, Real scale) {
  std::uniform_real_distribution<Real> d(-scale, scale);
  return Vec3(d(rng), d(rng), d(rng));
}

// A thread-like segment: end points about l apart, inner control points near the chord.
CubicBezier randomSegment(std::mt19937& rng, Real l, Real bend) {
  const Vec3 a = randomVec(rng, 2 * l), dir = randomVec(rng, 1).normalized();
  const Vec3 b = a + l * dir;
  return CubicBezier{{a, a + l / 3 * dir + bend * l * randomVec(rng, 1), b - l / 3 * dir + bend * l * randomVec(rng, 1), b}};
}

Real bruteForcePoint(const CubicBezier& c, const Vec3& q, int n) {
  Real best = 1e300;
  for (int i = 0; i <= n; ++i) best = std::min(best, (c.position(Real(i) / n) - q).norm());
  return best;
}

Real bruteForcePair(const CubicBezier& p, const CubicBezier& q, int n) {
  std::vector<Vec3> qs(n + 1);
  for (int j = 0; j <= n; ++j) qs[j] = q.position(Real(j) / n);
  Real best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const Vec3 x = p.position(Real(i) / n);
    for (const Vec3& y : qs) best = std::min(best, (x - y).squaredNorm());
  }
  return std::sqrt(best);
}

// The result is never farther than the best of a dense sampling (up to round-off), and the
// returned parameters reproduce the returned distance.
TEST(ClosestPoint, PointToCurveMatchesBruteForce) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 3000; ++trial) {
    const CubicBezier c = randomSegment(rng, 1.0, trial % 3 == 0 ? 0.6 : 0.1);
    const Vec3 q = randomVec(rng, 2.0);
    const CurvePoint r = closestPointOnCurve(c, q);
    ASSERT_GE(r.u, 0);
    ASSERT_LE(r.u, 1);
    EXPECT_NEAR(r.distance, (c.position(r.u) - q).norm(), 1e-14);
    EXPECT_LE(r.distance, bruteForcePoint(c, q, 2000) + 1e-12) << "trial " << trial;
  }
}

TEST(ClosestPoint, CurveToCurveMatchesBruteForceOnRandomPairs) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    const CubicBezier p = randomSegment(rng, 1.0, 0.3), q = randomSegment(rng, 1.0, 0.3);
    const CurvePair r = closestPointsBetweenCurves(p, q);
    EXPECT_NEAR(r.distance, (p.position(r.u) - q.position(r.v)).norm(), 1e-14);
    EXPECT_LE(r.distance, bruteForcePair(p, q, 300) + 1e-12) << "trial " << trial;
  }
}

// Near-parallel segments (the Hessian is nearly singular), crossing ones, and pairs that touch
// at their end points.
TEST(ClosestPoint, CurveToCurveHandlesParallelCrossingAndTouchingEnds) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 1500; ++trial) {
    const CubicBezier p = randomSegment(rng, 1.0, 0.05);
    CubicBezier q;
    const Vec3 offset = 1e-3 * randomVec(rng, 1);
    switch (trial % 3) {
      case 0:  // parallel, shifted along and across
        for (int i = 0; i < 4; ++i) q.p[i] = p.p[i] + 0.5 * unit(rng) * (p.p[3] - p.p[0]) + offset + 1e-6 * randomVec(rng, 1);
        break;
      case 1: {  // crossing: a segment through a point of p, in another direction
        const Vec3 m = p.position(unit(rng)) + offset;
        const Vec3 d = randomVec(rng, 1).normalized();
        q = lineAsBezier(m - 0.5 * d, m + 0.5 * d);
        break;
      }
      default: {  // end to end
        const Vec3 e = (trial & 4 ? p.p[0] : p.p[3]) + offset;
        const Vec3 d = randomVec(rng, 1).normalized();
        q = CubicBezier{{e, e + d / 3, e + 2 * d / 3 + 0.1 * randomVec(rng, 1), e + d}};
      }
    }
    const CurvePair r = closestPointsBetweenCurves(p, q);
    EXPECT_LE(r.distance, bruteForcePair(p, q, 300) + 1e-12) << "trial " << trial << " case " << trial % 3;
  }
}

TEST(ClosestPoint, CrossingLinesHaveAnalyticDistance) {
  const CubicBezier a = lineAsBezier(Vec3(-1, 0, 0), Vec3(1, 0, 0));
  const CubicBezier b = lineAsBezier(Vec3(0.3, -1, 0.2), Vec3(0.3, 1, 0.2));
  const CurvePair r = closestPointsBetweenCurves(a, b);
  EXPECT_NEAR(r.distance, 0.2, 1e-12);
  EXPECT_NEAR(r.u, 0.65, 1e-10);
  EXPECT_NEAR(r.v, 0.5, 1e-10);
}

}  // namespace
}  // namespace engine
