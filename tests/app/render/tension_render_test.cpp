// Offscreen EGL renders of a thread with a known tension profile: the colours at slack, warning
// and near-rupture segments, and the whole image against a committed reference.

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/render/offscreen.h"
#include "test_scene.h"

namespace app {
namespace {

constexpr int kWidth = 320, kHeight = 180;
const char* const kReference = "tests/app/render/tension_ramp_reference.png";

struct Frame {
  Image image;
  OrbitCamera camera;
};

Frame renderRamp(const RenderOptions& options = {}) {
  std::string error;
  auto gfx = OffscreenRenderer::create(kWidth, kHeight, 4, error);
  EXPECT_TRUE(gfx) << error;
  if (!gfx) return {};
  const WorldSnapshot s = testing_scene::tensionRamp();
  const Bounds b = sceneBounds(s);
  // From the front and a little above, the thread across the picture.
  const OrbitCamera camera = frameBounds(b, static_cast<float>(kWidth) / kHeight, -1.5708f, 0.3f);
  return {gfx->render(s, b, camera, options), camera};
}

struct Rgbf {
  float r, g, b;
};

// The most saturated pixel within 2 px of where the segment's middle projects: the tube is a
// few pixels wide and lit, so its core is where its colour shows.
Rgbf colourAtSegment(const Frame& f, int segment) {
  const Vec2f p = projectToPixel(f.camera, kWidth, kHeight, testing_scene::segmentMiddle(segment).cast<float>());
  Rgbf best{0, 0, 0};
  float bestSat = -1;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = static_cast<int>(std::lround(p.x())) + dx, y = static_cast<int>(std::lround(p.y())) + dy;
      if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
      const std::uint8_t* c = f.image.at(x, y);
      const Rgbf v{c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f};
      const float sat = std::max({v.r, v.g, v.b}) - std::min({v.r, v.g, v.b});
      if (sat > bestSat) {
        bestSat = sat;
        best = v;
      }
    }
  return best;
}

TEST(tension_render, SlackWarningAndNearRuptureColours) {
  const Frame f = renderRamp();
  ASSERT_EQ(f.image.width, kWidth);
  // Segment 3 carries 0.10 of rupture (slack): the thread's violet, blue over red over green.
  const Rgbf slack = colourAtSegment(f, 3);
  EXPECT_GT(slack.b, slack.r) << slack.r << " " << slack.g << " " << slack.b;
  EXPECT_GT(slack.r, slack.g + 0.1f) << slack.r << " " << slack.g << " " << slack.b;
  // Segment 16 carries 0.55 of rupture (just past the 0.5 warning): yellow.
  const Rgbf warn = colourAtSegment(f, 16);
  EXPECT_GT(warn.r, 0.5f) << warn.r << " " << warn.g << " " << warn.b;
  EXPECT_GT(warn.g, 0.4f) << warn.r << " " << warn.g << " " << warn.b;
  EXPECT_LT(warn.b, 0.5f * warn.g) << warn.r << " " << warn.g << " " << warn.b;
  // Segment 29 carries 0.99 of rupture: red.
  const Rgbf red = colourAtSegment(f, 29);
  EXPECT_GT(red.r, 0.4f) << red.r << " " << red.g << " " << red.b;
  EXPECT_GT(red.r, 2.5f * red.g) << red.r << " " << red.g << " " << red.b;
  EXPECT_GT(red.r, 2.5f * red.b) << red.r << " " << red.g << " " << red.b;
}

TEST(tension_render, CueOffShowsTheOwnColourEverywhere) {
  RenderOptions o;
  o.tube.tensionCue = false;
  const Frame f = renderRamp(o);
  ASSERT_EQ(f.image.width, kWidth);
  const Rgbf end = colourAtSegment(f, 29);
  EXPECT_GT(end.b, end.r) << end.r << " " << end.g << " " << end.b;
  EXPECT_GT(end.r, end.g) << end.r << " " << end.g << " " << end.b;
}

// The whole picture against the committed reference (SUTURESIM_UPDATE_REFERENCE=1 rewrites it):
// mean difference within 2 levels, and few pixels off by more than 24 (rasteriser differences
// at edges).
TEST(tension_render, MatchesTheReferenceImage) {
  const Frame f = renderRamp();
  ASSERT_EQ(f.image.width, kWidth);
  if (std::getenv("SUTURESIM_UPDATE_REFERENCE")) {
    ASSERT_EQ(writePng(kReference, f.image), "");
    GTEST_SKIP() << "reference rewritten: " << kReference;
  }
  const Image ref = readPng(kReference);
  ASSERT_EQ(ref.width, kWidth) << "missing " << kReference;
  ASSERT_EQ(ref.height, kHeight);
  double sum = 0;
  int off = 0;
  for (std::size_t i = 0; i < ref.rgb.size(); i += 3) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(static_cast<int>(ref.rgb[i + c]) - static_cast<int>(f.image.rgb[i + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    off += worst > 24 ? 1 : 0;
  }
  const double mean = sum / static_cast<double>(ref.rgb.size());
  EXPECT_LT(mean, 2.0);
  EXPECT_LT(off, kWidth * kHeight / 200) << off << " pixels differ by more than 24";
  if (mean >= 2.0 || off >= kWidth * kHeight / 200) writePng("/tmp/suturesim-tension-ramp-actual.png", f.image);
}

}  // namespace
}  // namespace app
