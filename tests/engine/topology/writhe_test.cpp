#include "engine/topology/writhe.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/thread/initial_shape.h"
#include "engine/topology/knot_curves.h"
#include "engine/topology/knot_diagram.h"
#include "tests/engine/topology/topology_fixtures.h"

namespace engine {
namespace {

TEST(Writhe, PlanarCurvesHaveNone) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> u(-1, 1);
  // A star-shaped polygon (no self-intersection, where the integrand would be singular).
  std::vector<Vec3> p;
  for (int k = 0; k < 60; ++k) {
    const Real a = 2 * kPi * k / 60, r = 1 + 0.5 * u(rng);
    p.emplace_back(r * std::cos(a), r * std::sin(a), 0);
  }
  EXPECT_NEAR(writhe(p, false), 0, 1e-12);
  EXPECT_NEAR(writhe(p, true), 0, 1e-12);
  // Turned out of the coordinate planes: still planar, up to the rounding of asin near +-1.
  const Quat q = test::randomRotation(rng);
  EXPECT_NEAR(writhe(test::transformed(p, q, Vec3(1, 2, 3), 0, rng), true), 0, 1e-6);
  // A straight line cut into collinear pieces and turned (rounding breaks the collinearity).
  std::vector<Vec3> line;
  for (int k = 0; k < 40; ++k) line.emplace_back(0.01 * k, 0, 0);
  EXPECT_NEAR(writhe(test::transformed(line, q, Vec3(0.1, 0.2, 0.3), 0, rng), false), 0, 1e-9);
}

// Writhe is the signed crossing number averaged over all view directions (Fuller 1971; the Gauss
// integral as an average over the sphere of directions).
TEST(Writhe, ClosedCurveEqualsAverageSignedCrossings) {
  for (const auto& curve : {torusKnot(2, 3, 1.0, 0.4, 240), figureEightKnot(1.0, 240), torusKnot(3, -4, 1.0, 0.45, 300)}) {
    const std::vector<Vec3> views = test::sphereDirections(2000);
    Real sum = 0;
    for (const Vec3& v : views) sum += projectCurve(curve, v).crossingSignSum();
    EXPECT_NEAR(writhe(curve, true), sum / static_cast<Real>(views.size()), 0.02);
  }
}

// A helix of radius a and pitch P (rise per turn) writhes 1 - cos(theta) per turn, theta the angle
// of its tangent to the axis (Fuller 1971, section 5): right-handed positive. The difference of
// two long open helices cancels their end effects.
TEST(Writhe, HelixPerTurnMatchesFuller) {
  for (const Real pitch : {0.5, 2.0, 6.0}) {
    const Real a = 1.0, cosTheta = pitch / std::hypot(2 * kPi * a, pitch), perTurn = std::hypot(2 * kPi * a, pitch);
    const auto helix = [&](int turns) { return helixCenterline(Vec3::Zero(), Vec3::UnitZ(), a, pitch, turns * perTurn); };
    const Real w = writhe(helix(24), false) - writhe(helix(12), false);
    EXPECT_NEAR(w, 12 * (1 - cosTheta), 0.02 * 12 * (1 - cosTheta)) << "pitch " << pitch;
  }
}

// A plectoneme: a thread folded back on itself, the two halves interwound as a double helix of
// radius a and n turns about z, with a straight tail per half. Per turn, each half is a helix
// writhing 1 - cos(alpha) (Fuller 1971, alpha the angle of its tangent to the axis) and the two
// halves, running opposite ways, link -1: Wr = Wr1 + Wr2 + 2 Lk12 = -2 cos(alpha) per turn.
std::vector<Vec3> plectoneme(Real turns, Real a, Real pitch) {
  std::vector<Vec3> out;
  const int n = static_cast<int>(64 * turns) + 1;
  const Real height = turns * pitch;
  for (int k = 0; k <= 20; ++k) out.emplace_back(a, 0, -0.2 + 0.01 * k);  // tail in
  for (int k = 1; k <= n; ++k) {
    const Real u = Real(k) / n, phi = 2 * kPi * turns * u;
    out.emplace_back(a * std::cos(phi), a * std::sin(phi), height * u);
  }
  // The end loop: half a turn over the top to the other strand.
  const Real phiTop = 2 * kPi * turns;
  for (int k = 1; k < 16; ++k) {
    const Real b = kPi * k / 16;
    out.emplace_back(a * std::cos(phiTop) * std::cos(b), a * std::sin(phiTop) * std::cos(b), height + a * std::sin(b));
  }
  for (int k = n; k >= 1; --k) {
    const Real u = Real(k) / n, phi = 2 * kPi * turns * u;
    out.emplace_back(-a * std::cos(phi), -a * std::sin(phi), height * u);
  }
  for (int k = 0; k <= 20; ++k) out.emplace_back(-a, 0, -0.01 * k);  // tail out
  return out;
}

TEST(Writhe, PlectonemeWritheGrowsWithItsTurns) {
  const Real a = 0.01, pitch = 0.04, alpha = std::atan2(2 * kPi * a, pitch);
  Real previous = 0;
  for (int turns = 1; turns <= 6; ++turns) {
    const Real w = writhe(plectoneme(turns, a, pitch), false);
    EXPECT_LT(w, previous - std::cos(alpha)) << turns << " turns";
    previous = w;
  }
  // Per added turn (the ends cancel in the difference): -2 cos(alpha) within 2%.
  const Real perTurn = writhe(plectoneme(8, a, pitch), false) - writhe(plectoneme(4, a, pitch), false);
  EXPECT_NEAR(perTurn / 4, -2 * std::cos(alpha), 0.02 * 2 * std::cos(alpha));
}

TEST(Linking, HopfAndTorusLinksAreIntegers) {
  std::vector<Vec3> a, b;
  for (int k = 0; k < 200; ++k) {
    const Real t = 2 * kPi * k / 200;
    a.emplace_back(std::cos(t), std::sin(t), 0);
    b.emplace_back(1 + std::cos(t), 0, std::sin(t));
  }
  EXPECT_NEAR(std::abs(gaussLinkingIntegral(a, true, b, true)), 1, 1e-9);
  // The two components of the torus link T(2, 4), (1, 2) curves on one torus half a meridian
  // apart, link twice (Rolfsen 1976, 5.D).
  std::vector<Vec3> c0, c1;
  for (int k = 0; k < 400; ++k) {
    const Real t = 2 * kPi * k / 400;
    for (const Real phase : {0.0, kPi}) {
      const Real rho = 1 + 0.4 * std::cos(2 * t + phase);
      (phase == 0 ? c0 : c1).emplace_back(rho * std::cos(t), rho * std::sin(t), 0.4 * std::sin(2 * t + phase));
    }
  }
  const Real lk = gaussLinkingIntegral(c0, true, c1, true);
  EXPECT_NEAR(std::abs(lk), 2, 1e-9);
  EXPECT_NEAR(gaussLinkingIntegral(c1, true, c0, true), lk, 1e-9);
}

// Calugareanu-White: Lk(C, C + eps U) = Wr(C) + Tw(C, U). On a torus knot T(p, q) framed by the
// torus normal the ribbon's two edges lie on parallel tori and link p q times.
TEST(Ribbon, WritheAndTwistAddToLinking) {
  const int p = 2, q = 3, n = 1200;
  const Real R = 1.0, r = 0.4, eps = 0.02;
  std::vector<Vec3> c, u, edge;
  for (int k = 0; k < n; ++k) {
    const Real t = 2 * kPi * k / n;
    const Vec3 normal(std::cos(p * t) * std::cos(q * t), std::sin(p * t) * std::cos(q * t), -std::sin(q * t));
    c.push_back(Vec3((R + r * std::cos(q * t)) * std::cos(p * t), (R + r * std::cos(q * t)) * std::sin(p * t), -r * std::sin(q * t)));
    u.push_back(normal);
    edge.push_back(c.back() + eps * normal);
  }
  const Real lk = gaussLinkingIntegral(c, true, edge, true);
  EXPECT_NEAR(lk, p * q, 1e-6);
  EXPECT_NEAR(writhe(c, true) + ribbonTwist(c, u, true), lk, 0.01);
}

}  // namespace
}  // namespace engine
