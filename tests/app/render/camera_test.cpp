#include "app/render/camera.h"

#include <gtest/gtest.h>

#include "test_scene.h"

namespace app {
namespace {

TEST(camera, DefaultFramingSeesTheWholeBox) {
  const Bounds box{engine::Vec3(-0.12, -0.01, -0.12), engine::Vec3(0.12, 0.01, 0.0)};
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{320, 180}, std::pair{600, 800}}) {
    const OrbitCamera c = frameBounds(box, static_cast<float>(w) / static_cast<float>(h));
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
    for (int k = 0; k < 8; ++k) {
      const engine::Vec3 p((k & 1 ? box.hi : box.lo).x(), (k & 2 ? box.hi : box.lo).y(), (k & 4 ? box.hi : box.lo).z());
      const Vec2f px = projectToPixel(c, w, h, p.cast<float>());
      minX = std::min(minX, px.x());
      maxX = std::max(maxX, px.x());
      minY = std::min(minY, px.y());
      maxY = std::max(maxY, px.y());
    }
    EXPECT_GE(minX, 0.0f);
    EXPECT_LE(maxX, static_cast<float>(w));
    EXPECT_GE(minY, 0.0f);
    EXPECT_LE(maxY, static_cast<float>(h));
    // Framed, not lost in the distance: the box spans most of one dimension.
    EXPECT_GT(std::max((maxX - minX) / static_cast<float>(w), (maxY - minY) / static_cast<float>(h)), 0.7f);
  }
}

TEST(camera, ProjectsTheTargetToTheCentre) {
  OrbitCamera c;
  c.target = Vec3f(0.1f, 0.2f, 0.3f);
  const Vec2f p = projectToPixel(c, 640, 360, c.target);
  EXPECT_NEAR(p.x(), 320.0f, 1e-3f);
  EXPECT_NEAR(p.y(), 180.0f, 1e-3f);
  // Screen right and up are where the camera's axes say.
  const Vec2f r = projectToPixel(c, 640, 360, c.target + 0.01f * c.right());
  const Vec2f u = projectToPixel(c, 640, 360, c.target + 0.01f * c.up());
  EXPECT_GT(r.x(), 320.0f);
  EXPECT_LT(u.y(), 180.0f);
}

TEST(scene_bounds, AHangingThreadReachesItsLengthBelowTheAnchor) {
  WorldSnapshot s = testing_scene::tensionRamp();
  s.threads[0].anchored[0] = 1;
  const Bounds b = sceneBounds(s);
  EXPECT_NEAR(b.lo.z(), -testing_scene::kLength, 1e-12);
  EXPECT_NEAR(b.lo.x(), -testing_scene::kLength, 1e-12);
  EXPECT_NEAR(b.hi.x(), testing_scene::kLength, 1e-12);
  EXPECT_NEAR(b.hi.z(), 0.0, 1e-12);
}

}  // namespace
}  // namespace app
