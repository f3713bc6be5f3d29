#include "app/render/color_cues.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace app {
namespace {

constexpr Rgb kViolet{0.5f, 0.2f, 0.8f};

TEST(tension_color, SlackKeepsTheThreadsOwnColour) {
  const TensionCue cue;
  EXPECT_EQ(tensionColor(cue, kViolet, 0.0, 17.4), kViolet);
  EXPECT_EQ(tensionColor(cue, kViolet, 0.49 * 17.4, 17.4), kViolet);
  EXPECT_EQ(tensionColor(cue, kViolet, -3.0, 17.4), kViolet);  // compression
}

TEST(tension_color, YellowAtTheWarningFractionRedAtRupture) {
  const TensionCue cue;
  EXPECT_EQ(tensionColor(cue, kViolet, 0.5 * 17.4, 17.4), cue.warningColor);
  EXPECT_EQ(tensionColor(cue, kViolet, 17.4, 17.4), cue.ruptureColor);
  EXPECT_EQ(tensionColor(cue, kViolet, 30.0, 17.4), cue.ruptureColor);  // beyond: clamped
  const Rgb mid = tensionColor(cue, kViolet, 0.75 * 17.4, 17.4);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mid[i], 0.5f * (cue.warningColor[i] + cue.ruptureColor[i]), 1e-6);
}

TEST(tension_color, ThresholdIsData) {
  TensionCue cue;
  cue.warningFraction = 0.8;
  EXPECT_EQ(tensionColor(cue, kViolet, 0.7 * 10, 10), kViolet);
  EXPECT_EQ(tensionColor(cue, kViolet, 0.8 * 10, 10), cue.warningColor);
  cue.enabled = false;
  EXPECT_EQ(tensionColor(cue, kViolet, 10, 10), kViolet);
}

class cue_file : public testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() / ("suturesim-cues-" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(path_) << text;
    return path_.string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(cue_file, ReadsEveryField) {
  const ColorCuesLoad c = loadColorCues(write(
      "tension:\n  warning_fraction: 0.6\n  warning_colour: [1, 1, 0]\n  rupture_colour: [1, 0, 0]\n"
      "thread_colours:\n  default: [0.1, 0.2, 0.3]\n  nylon: [0, 0, 1]\nfloor_colour: [0.2, 0.2, 0.2]\n"));
  ASSERT_TRUE(c.cues) << c.error;
  EXPECT_DOUBLE_EQ(c.cues->tension.warningFraction, 0.6);
  EXPECT_EQ(c.cues->tension.warningColor, (Rgb{1, 1, 0}));
  EXPECT_EQ(c.cues->threadColor("nylon"), (Rgb{0, 0, 1}));
  EXPECT_EQ(c.cues->threadColor("unknown"), (Rgb{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(c.cues->threadColor("vicryl-3-0"), ColorCues{}.threadColor("vicryl-3-0"));  // default kept
}

TEST_F(cue_file, ErrorsNameLineAndColumn) {
  const std::string path = write("tension:\n  warning_fraction: 1.5\n");
  const ColorCuesLoad c = loadColorCues(path);
  EXPECT_FALSE(c.cues);
  EXPECT_EQ(c.error.rfind(path + ":2:21: ", 0), 0u) << c.error;
  EXPECT_NE(loadColorCues(write("floor_colour: [1, 2]\n")).error.find(":1:15: 'floor_colour' must be"), std::string::npos);
  EXPECT_NE(loadColorCues(write("flor_colour: [1, 1, 1]\n")).error.find(":1:1: unknown key 'flor_colour'"), std::string::npos);
  EXPECT_NE(loadColorCues("/nonexistent/cues.yaml").error.find("cannot open"), std::string::npos);
}

TEST(cue_file_shipped, TheProjectsFileLoads) {
  const ColorCuesLoad c = loadColorCues("assets/colour_cues.yaml");
  ASSERT_TRUE(c.cues) << c.error;
  EXPECT_DOUBLE_EQ(c.cues->tension.warningFraction, TensionCue{}.warningFraction);
}

}  // namespace
}  // namespace app
