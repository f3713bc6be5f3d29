#include "engine/topology/knot_invariants.h"

#include <gtest/gtest.h>

#include "engine/thread/initial_shape.h"
#include "engine/topology/knot_curves.h"
#include "engine/topology/writhe.h"
#include "tests/engine/topology/topology_fixtures.h"

namespace engine {
namespace {

// The invariants of a closed curve under random turns and noise, with the signature checked against
// the other checkerboard colouring of the same diagram.
void expectClosed(const std::vector<Vec3>& curve, std::int64_t det, int sig, Real noise, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 4; ++trial) {
    const auto p = test::transformed(curve, test::randomRotation(rng), Vec3(0.3, -0.2, 0.1), noise, rng);
    const KnotDiagram d = projectGeneric(p);
    EXPECT_EQ(knotDeterminant(d), det) << "trial " << trial;
    EXPECT_EQ(knotSignature(d), sig) << "trial " << trial;
    EXPECT_EQ(knotSignature(d, true), sig) << "trial " << trial;
  }
}

void expectOpen(const std::vector<Vec3>& curve, std::int64_t det, int sig, Real noise, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 4; ++trial) {
    const auto p = test::transformed(curve, test::randomRotation(rng), Vec3(0.01, 0.02, -0.01), noise, rng);
    const KnotInvariants k = openCurveInvariants(p);
    EXPECT_EQ(k.determinant, det) << "trial " << trial;
    EXPECT_EQ(k.signature, sig) << "trial " << trial;
  }
}

TEST(KnotInvariants, Unknots) {
  std::vector<Vec3> circle;
  for (int k = 0; k < 100; ++k) circle.emplace_back(std::cos(2 * kPi * k / 100), std::sin(2 * kPi * k / 100), 0);
  expectClosed(circle, 1, 0, 0, 1);
  // A random wiggle that stays a graph over the circle's angle (so an unknot) yet crosses itself in
  // most views.
  std::mt19937 rng(3);
  std::normal_distribution<Real> g(0, 1);
  for (int s = 0; s < 3; ++s) {
    std::array<Real, 12> c;
    for (Real& x : c) x = g(rng);
    std::vector<Vec3> w;
    for (int k = 0; k < 300; ++k) {
      const Real t = 2 * kPi * k / 300;
      const Real r = 1 + 0.25 * (c[0] * std::cos(3 * t) + c[1] * std::sin(5 * t) + c[2] * std::cos(7 * t));
      const Real z = 0.8 * (c[3] * std::sin(2 * t) + c[4] * std::cos(4 * t) + c[5] * std::sin(9 * t));
      w.emplace_back(r * std::cos(t), r * std::sin(t), z);
    }
    expectClosed(w, 1, 0, 0.005, 10 + s);
  }
  EXPECT_EQ(classifyKnot(1, 0), KnotType::Unknot);
}

TEST(KnotInvariants, Trefoils) {
  expectClosed(torusKnot(2, 3, 1.0, 0.4, 240), 3, -2, 0.01, 2);
  expectClosed(torusKnot(2, -3, 1.0, 0.4, 240), 3, 2, 0.01, 3);
  EXPECT_EQ(closedCurveInvariants(torusKnot(2, 3, 1.0, 0.4, 240)).type, KnotType::RightTrefoil);
  EXPECT_EQ(closedCurveInvariants(torusKnot(3, -2, 1.0, 0.4, 240)).type, KnotType::LeftTrefoil);
}

// The engine's loose overhand knot (an open trefoil with tails) and its mirror image: opposite
// signatures, with the sign of their writhe (right-handed: positive writhe, signature -2).
TEST(KnotInvariants, OverhandKnotsAreTrefoils) {
  const std::vector<Vec3> knot = overhandKnotCenterline(Vec3::Zero(), 0.01, 0.1, 1e-3);
  ASSERT_FALSE(knot.empty());
  std::vector<Vec3> mirror;
  for (const Vec3& x : knot) mirror.emplace_back(-x.x(), x.y(), x.z());
  const KnotInvariants a = openCurveInvariants(knot), b = openCurveInvariants(mirror);
  EXPECT_EQ(a.determinant, 3);
  EXPECT_EQ(b.determinant, 3);
  EXPECT_EQ(a.signature, -b.signature);
  EXPECT_EQ(a.signature, writhe(knot, false) > 0 ? -2 : 2);
  expectOpen(knot, 3, a.signature, 2e-5, 4);
}

TEST(KnotInvariants, FigureEight) {
  expectClosed(figureEightKnot(1.0, 300), 5, 0, 0.01, 5);
  EXPECT_EQ(closedCurveInvariants(figureEightKnot(1.0, 300)).type, KnotType::FigureEight);
  // The cinquefoil has the same determinant; the signature tells them apart.
  const KnotInvariants c = closedCurveInvariants(torusKnot(2, 5, 1.0, 0.4, 400));
  EXPECT_EQ(c.determinant, 5);
  EXPECT_EQ(c.signature, -4);
  EXPECT_EQ(c.type, KnotType::Other);
}

// Square and granny knots as sums of two overhand knots, closed at infinity: determinant 9 both,
// signature 0 against +-4.
TEST(KnotInvariants, SquareAndGranny) {
  const auto square = overhandKnotSequence({false, true}, 0.01, 1e-3, 0.03);
  const auto granny = overhandKnotSequence({false, false}, 0.01, 1e-3, 0.03);
  const auto grannyMirror = overhandKnotSequence({true, true}, 0.01, 1e-3, 0.03);
  const int trefoil = openCurveInvariants(overhandKnotSequence({false}, 0.01, 1e-3, 0.03)).signature;
  ASSERT_EQ(std::abs(trefoil), 2);
  expectOpen(square, 9, 0, 2e-5, 6);
  expectOpen(granny, 9, 2 * trefoil, 2e-5, 7);
  expectOpen(grannyMirror, 9, -2 * trefoil, 2e-5, 8);
  EXPECT_EQ(openCurveInvariants(square).type, KnotType::SquareKnot);
  EXPECT_FALSE(openCurveInvariants(square).sameKnot(openCurveInvariants(granny)));
  EXPECT_TRUE(openCurveInvariants(granny).sameKnot(openCurveInvariants(overhandKnotSequence({false, false}, 0.012, 1e-3, 0.02))));
  EXPECT_EQ(openCurveInvariants(granny).type, trefoil < 0 ? KnotType::RightGranny : KnotType::LeftGranny);
}

}  // namespace
}  // namespace engine
