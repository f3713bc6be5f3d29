#include "app/render/tube.h"

#include <gtest/gtest.h>

#include "test_scene.h"

namespace app {
namespace {

using testing_scene::kSegments;

TEST(tube, SampledTensionIsExactAtMidSegmentsAndContinuousAtNodes) {
  const ThreadView t = testing_scene::tensionRamp().threads[0];
  for (int i = 0; i < kSegments; ++i) EXPECT_DOUBLE_EQ(sampleTension(t, i, 0.5), t.tension[i]);
  for (int i = 0; i + 1 < kSegments; ++i) EXPECT_NEAR(sampleTension(t, i, 1.0), sampleTension(t, i + 1, 0.0), 1e-12);
  EXPECT_DOUBLE_EQ(sampleTension(t, 0, 0.0), t.tension[0]);
}

TEST(tube, RingsFollowTheCentrelineAtTheThreadRadius) {
  const ThreadView t = testing_scene::tensionRamp().threads[0];
  TubeSettings s;
  s.samplesPerSegment = 4;
  s.sides = 8;
  std::vector<TubeVertex> v;
  std::vector<std::uint32_t> idx;
  appendTube(t, ColorCues{}, s, v, idx);
  const int rings = kSegments * s.samplesPerSegment + 1;
  ASSERT_GE(v.size(), static_cast<std::size_t>(rings * s.sides));
  for (int k = 0; k < rings * s.sides; ++k) {
    // The straight thread lies on the x axis: normals are unit and perpendicular to it.
    const engine::Vec3 n(v[k].normal[0], v[k].normal[1], v[k].normal[2]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-5);
    EXPECT_NEAR(n.x(), 0.0, 1e-5);
    EXPECT_NEAR(v[k].centre[1], 0.0f, 1e-7);
    EXPECT_FLOAT_EQ(v[k].radius, 0.125e-3f);
  }
  for (std::uint32_t i : idx) EXPECT_LT(i, v.size());
  EXPECT_EQ(idx.size() % 3, 0u);
}

TEST(tube, ColoursFollowTheTensionCue) {
  const ThreadView t = testing_scene::tensionRamp().threads[0];
  const ColorCues cues;
  TubeSettings s;
  s.samplesPerSegment = 2;  // a ring at every mid-segment
  s.sides = 4;
  std::vector<TubeVertex> v;
  std::vector<std::uint32_t> idx;
  appendTube(t, cues, s, v, idx);
  auto colourOfMiddle = [&](int segment) {
    const TubeVertex& x = v[static_cast<std::size_t>((2 * segment + 1) * s.sides)];
    return Rgb{x.color[0], x.color[1], x.color[2]};
  };
  EXPECT_EQ(colourOfMiddle(0), cues.threadColor("vicryl-3-0"));
  EXPECT_EQ(colourOfMiddle(kSegments - 1), tensionColor(cues.tension, {}, t.tension.back(), t.ruptureForce));
  s.tensionCue = false;
  v.clear();
  idx.clear();
  appendTube(t, cues, s, v, idx);
  EXPECT_EQ(colourOfMiddle(kSegments - 1), cues.threadColor("vicryl-3-0"));
}

}  // namespace
}  // namespace app
