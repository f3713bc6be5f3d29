// Offscreen EGL renders of a needle driver pressed into the FRS dome (Jourdes 2022, section
// 4.3.2): its jaws turn from steel to orange and the dome from blue to pink; lifted clear, or
// with the cues switched off, both keep their own colours.

#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

#include "app/render/offscreen.h"
#include "instrument_scene.h"

namespace app {
namespace {

constexpr int kWidth = 480, kHeight = 270;

struct Rgbf {
  float r, g, b;
  float saturation() const { return std::max({r, g, b}) - std::min({r, g, b}); }
};

struct Frame {
  Image image;
  OrbitCamera camera;
  WorldSnapshot snapshot;
};

// From the front (the trainee's side, -y), a little above, 14 cm from the crown.
Frame render(double into, const ColorCues& cues, const char* dump) {
  std::string error;
  auto gfx = OffscreenRenderer::create(kWidth, kHeight, 4, error);
  EXPECT_TRUE(gfx) << error;
  if (!gfx) return {};
  gfx->renderer().setColorCues(cues);
  const auto world = testing_scene::domeWithDriver(into);
  Frame f;
  f.snapshot = takeSnapshot(*world);
  f.camera.target = Vec3f(0, 0, 0.085f);
  f.camera.distance = 0.14f;
  f.camera.yaw = -1.5708f;
  f.camera.pitch = 0.3f;
  f.image = gfx->render(f.snapshot, sceneBounds(f.snapshot), f.camera, RenderOptions{});
  if (std::getenv("SUTURESIM_RENDER_DUMP")) writePng(std::string("/tmp/suturesim-") + dump + ".png", f.image);
  return f;
}

// The mean colour of the 5 x 5 pixels around where `p` projects.
Rgbf colourAt(const Frame& f, const engine::Vec3& p) {
  const Vec2f q = projectToPixel(f.camera, kWidth, kHeight, p.cast<float>());
  Rgbf sum{0, 0, 0};
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = std::clamp(static_cast<int>(std::lround(q.x())) + dx, 0, kWidth - 1);
      const int y = std::clamp(static_cast<int>(std::lround(q.y())) + dy, 0, kHeight - 1);
      const std::uint8_t* c = f.image.at(x, y);
      sum.r += c[0] / 255.0f / 25;
      sum.g += c[1] / 255.0f / 25;
      sum.b += c[2] / 255.0f / 25;
    }
  return sum;
}

// On the upper jaw's axis (a jaw radius to the opening side), 6 mm behind the tip: above the skin.
engine::Vec3 jawPoint(double into) {
  const engine::Vec3 dir = testing_scene::driverDirection();
  const engine::Vec3 tip = engine::Vec3(0, 0, testing_scene::kDomeRadius) + into * dir;
  return tip - 6e-3 * dir + 1e-3 * dir.cross(engine::Vec3::UnitY());
}

// The crown 25 degrees towards +x, clear of the instrument (it comes from -x).
engine::Vec3 domePoint() {
  const double a = 25 * 3.14159265358979 / 180;
  return testing_scene::kDomeRadius * engine::Vec3(std::sin(a), 0, std::cos(a));
}

std::string str(const Rgbf& c) {
  return std::to_string(c.r) + " " + std::to_string(c.g) + " " + std::to_string(c.b);
}

TEST(instrument_cue_render, PressedJawsOrangeAndThePinkDome) {
  const Frame f = render(2.5e-3, ColorCues{}, "instrument-pressed");
  ASSERT_EQ(f.image.width, kWidth);
  // The model's force: 1000 N/m times the two jaws' overlaps (about 2 mm each).
  const double force = f.snapshot.instruments.at(0).force();
  EXPECT_GT(force, 3.75);  // past the middle of the jaws' 2.5-5 N blend
  EXPECT_GT(f.snapshot.shapeCues[0].force, 2.0);  // the dome in full pink
  const Rgbf jaw = colourAt(f, jawPoint(2.5e-3));
  EXPECT_GT(jaw.r, jaw.g + 0.12f) << str(jaw);
  EXPECT_GT(jaw.g, jaw.b + 0.12f) << str(jaw);
  const Rgbf dome = colourAt(f, domePoint());
  EXPECT_GT(dome.r, dome.b + 0.1f) << str(dome);
  EXPECT_GT(dome.b, dome.g) << str(dome);
}

TEST(instrument_cue_render, ClearOfTheDomeSteelAndBlue) {
  const Frame f = render(-4e-3, ColorCues{}, "instrument-clear");
  ASSERT_EQ(f.image.width, kWidth);
  EXPECT_EQ(f.snapshot.instruments.at(0).force(), 0);
  const Rgbf jaw = colourAt(f, jawPoint(-4e-3));
  EXPECT_LT(jaw.saturation(), 0.08f) << str(jaw);
  EXPECT_GT(jaw.r, 0.3f) << str(jaw);  // lit steel, not shadow
  const Rgbf dome = colourAt(f, domePoint());
  EXPECT_GT(dome.b, dome.r + 0.2f) << str(dome);
}

TEST(instrument_cue_render, CuesSwitchedOff) {
  ColorCues cues;
  cues.instrumentForce.enabled = false;
  cues.obstacleForce.enabled = false;
  const Frame f = render(2.5e-3, cues, "instrument-cues-off");
  ASSERT_EQ(f.image.width, kWidth);
  const Rgbf jaw = colourAt(f, jawPoint(2.5e-3));
  EXPECT_LT(jaw.saturation(), 0.08f) << str(jaw);
  const Rgbf dome = colourAt(f, domePoint());
  EXPECT_GT(dome.b, dome.r + 0.2f) << str(dome);
}

}  // namespace
}  // namespace app
