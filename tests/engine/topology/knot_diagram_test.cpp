#include "engine/topology/knot_diagram.h"

#include <gtest/gtest.h>

#include "engine/topology/knot_curves.h"
#include "tests/engine/topology/topology_fixtures.h"

namespace engine {
namespace {

// T(2, 3) seen down its axis: the textbook trefoil diagram, three crossings of one sign, alternating.
TEST(KnotDiagram, TorusTrefoilFromAbove) {
  const KnotDiagram d = projectCurve(torusKnot(2, 3, 1.0, 0.4, 300), Vec3(0.01, 0.02, 1).normalized());
  ASSERT_EQ(d.crossings.size(), 3u);
  EXPECT_EQ(d.crossingSignSum(), 3);  // positive crossings: T(2, 3) is right-handed
  const std::vector<int> code = d.gaussCode();
  ASSERT_EQ(code.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NE(code[k] > 0, code[(k + 1) % 6] > 0);  // over, under, over, ...
  const KnotDiagram mirror = projectCurve(torusKnot(2, -3, 1.0, 0.4, 300), Vec3(0.01, 0.02, 1).normalized());
  EXPECT_EQ(mirror.crossingSignSum(), -3);
}

// A crossing through a vertex of the other strand counts once.
TEST(KnotDiagram, CrossingThroughAVertexCountsOnce) {
  const std::vector<Vec3> p{{-1, -1, 0}, {0, 0, 0}, {1, 1, 0}, {1, -1, 0.5}, {-1, 1, 0.5}};
  const KnotDiagram d = projectCurve(p, Vec3::UnitZ());
  ASSERT_EQ(d.crossings.size(), 1u);
  EXPECT_GT(d.crossings[0].depthGap, 0.4);
}

// The closure at infinity of a straight or gently bent open curve adds no crossings, and a generic
// view of a flat curve is not its edge-on view.
TEST(KnotDiagram, ClosureAndGenericViewAddNoCrossings) {
  std::vector<Vec3> arc;
  for (int k = 0; k <= 50; ++k) arc.emplace_back(k * 0.02, 0.3 * std::sin(k * 0.1), 0);
  const ClosedCurve c = closeAtInfinity(arc);
  EXPECT_EQ(c.curveSegments, 50);
  EXPECT_TRUE(projectGeneric(c.points).crossings.empty());
  std::vector<Vec3> ring;
  for (int k = 0; k < 64; ++k) ring.emplace_back(std::cos(2 * kPi * k / 64), 0, std::sin(2 * kPi * k / 64));
  EXPECT_TRUE(projectGeneric(ring).crossings.empty());
}

// The generic view avoids grazing crossings: its smallest crossing angle is well away from zero
// for any turn of the input.
TEST(KnotDiagram, GenericViewIsNotDegenerate) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const auto curve = test::transformed(figureEightKnot(1.0, 300), test::randomRotation(rng), Vec3::Zero(), 0, rng);
    const KnotDiagram d = projectGeneric(curve);
    EXPECT_GE(d.minSinAngle, 0.05);
    EXPECT_GE(d.crossings.size(), 4u);
  }
}

}  // namespace
}  // namespace engine
