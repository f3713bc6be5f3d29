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

constexpr Rgb kSteel{0.74f, 0.76f, 0.79f};

// Own colour up to the onset (half of 5 N), the cue colour in full from 5 N, linear between:
// 3.75 N is the middle.
TEST(load_color, OwnColourBelowTheOnsetFullColourFromTheFullLoad) {
  const LoadCue cue{true, 5.0, 0.5, {1.0f, 0.5f, 0.0f}};
  EXPECT_EQ(loadColor(cue, kSteel, 0.0), kSteel);
  EXPECT_EQ(loadColor(cue, kSteel, 2.5), kSteel);
  EXPECT_EQ(loadColor(cue, kSteel, 5.0), cue.color);
  EXPECT_EQ(loadColor(cue, kSteel, 40.0), cue.color);  // beyond: clamped
  const Rgb mid = loadColor(cue, kSteel, 3.75);
  EXPECT_FLOAT_EQ(mid[0], 0.5f * (0.74f + 1.0f));
  EXPECT_FLOAT_EQ(mid[1], 0.5f * (0.76f + 0.5f));
  EXPECT_FLOAT_EQ(mid[2], 0.5f * 0.79f);
}

// Onset 0 (the obstacle cue): any force tints, a quarter of the full force a quarter of the way;
// none, or the cue off, leaves the own colour.
TEST(load_color, OnsetZeroTintsFromTheFirstTouch) {
  LoadCue cue{true, 2.0, 0.0, {1.0f, 0.4f, 0.7f}};
  const Rgb blue{0.32f, 0.52f, 0.82f};
  EXPECT_EQ(loadColor(cue, blue, 0.0), blue);
  const Rgb q = loadColor(cue, blue, 0.5);
  EXPECT_FLOAT_EQ(q[0], 0.75f * 0.32f + 0.25f * 1.0f);
  EXPECT_FLOAT_EQ(q[1], 0.75f * 0.52f + 0.25f * 0.4f);
  EXPECT_FLOAT_EQ(q[2], 0.75f * 0.82f + 0.25f * 0.7f);
  cue.enabled = false;
  EXPECT_EQ(loadColor(cue, blue, 2.0), blue);
}

// The FRS exercise's block (tension_warning 0.5, instrument_force_warning 5, dome_force_warning 2)
// with other numbers: the jaws are orange in full at 8 N, steel up to 4 N (onset 0.5 kept); the
// dome pink at 3 N; the thread yellow from 0.6 of rupture.
TEST(exercise_warnings, SetTheThresholdsAndKeepTheRest) {
  ColorCues base;
  base.obstacleForce.enabled = false;
  const ColorCues c = withExerciseWarnings(base, 0.6, 8.0, 3.0);
  EXPECT_DOUBLE_EQ(c.tension.warningFraction, 0.6);
  EXPECT_DOUBLE_EQ(c.instrumentForce.fullLoad, 8.0);
  EXPECT_DOUBLE_EQ(c.instrumentForce.onsetFraction, 0.5);
  EXPECT_DOUBLE_EQ(c.obstacleForce.fullLoad, 3.0);
  EXPECT_FALSE(c.obstacleForce.enabled);
  EXPECT_EQ(loadColor(c.instrumentForce, c.instrumentColor, 4.0), c.instrumentColor);
  EXPECT_EQ(loadColor(c.instrumentForce, c.instrumentColor, 8.0), c.instrumentForce.color);
  EXPECT_EQ(tensionColor(c.tension, kViolet, 0.6 * 17.4, 17.4), c.tension.warningColor);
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

TEST_F(cue_file, ReadsTheLoadCues) {
  const ColorCuesLoad c = loadColorCues(write(
      "instrument_force:\n  full_force: 8\n  onset_fraction: 0.25\n  colour: [1, 0.5, 0]\n"
      "obstacle_force:\n  enabled: false\n  full_force: 3.5\n"
      "needle_load:\n  onset_fraction: 0.9\n  colour: [1, 0, 0]\n"
      "instrument_colour: [0.7, 0.7, 0.7]\nshaft_colour: [0.1, 0.1, 0.1]\nneedle_colour: [0.9, 0.9, 0.9]\n"));
  ASSERT_TRUE(c.cues) << c.error;
  EXPECT_DOUBLE_EQ(c.cues->instrumentForce.fullLoad, 8);
  EXPECT_DOUBLE_EQ(c.cues->instrumentForce.onsetFraction, 0.25);
  EXPECT_EQ(c.cues->instrumentForce.color, (Rgb{1, 0.5f, 0}));
  EXPECT_FALSE(c.cues->obstacleForce.enabled);
  EXPECT_DOUBLE_EQ(c.cues->obstacleForce.fullLoad, 3.5);
  EXPECT_EQ(c.cues->obstacleForce.color, ColorCues{}.obstacleForce.color);  // default kept
  EXPECT_DOUBLE_EQ(c.cues->needleLoad.onsetFraction, 0.9);
  EXPECT_DOUBLE_EQ(c.cues->needleLoad.fullLoad, 1.0);  // breakage: fixed
  EXPECT_EQ(c.cues->instrumentColor, (Rgb{0.7f, 0.7f, 0.7f}));
  EXPECT_EQ(c.cues->shaftColor, (Rgb{0.1f, 0.1f, 0.1f}));
  EXPECT_EQ(c.cues->needleColor, (Rgb{0.9f, 0.9f, 0.9f}));
}

TEST_F(cue_file, LoadCueErrorsNameLineAndColumn) {
  std::string path = write("instrument_force:\n  full_force: -2\n");
  EXPECT_EQ(loadColorCues(path).error, path + ":2:15: 'full_force' must be a positive number of newtons");
  path = write("obstacle_force:\n  enabled: true\n  onset_fraction: 1\n");
  EXPECT_EQ(loadColorCues(path).error, path + ":3:19: 'onset_fraction' must be a number in [0, 1)");
  path = write("needle_load:\n  full_force: 1\n");  // the needle's full load is its breakage
  EXPECT_EQ(loadColorCues(path).error, path + ":2:3: unknown key 'full_force' in 'needle_load'");
  path = write("obstacle_force: [1, 2]\n");
  EXPECT_EQ(loadColorCues(path).error, path + ":1:17: 'obstacle_force' must be a map");
  path = write("instrument_force:\n  enabled: maybe\n");
  EXPECT_EQ(loadColorCues(path).error, path + ":2:12: 'enabled' must be true or false");
}

// The shipped file documents the built-in defaults: loading it changes nothing.
TEST(cue_file_shipped, TheProjectsFileLoads) {
  const ColorCuesLoad c = loadColorCues("assets/colour_cues.yaml");
  ASSERT_TRUE(c.cues) << c.error;
  const ColorCues d;
  EXPECT_DOUBLE_EQ(c.cues->tension.warningFraction, d.tension.warningFraction);
  for (const auto& [file, builtIn] : {std::pair{c.cues->instrumentForce, d.instrumentForce},
                                      std::pair{c.cues->obstacleForce, d.obstacleForce},
                                      std::pair{c.cues->needleLoad, d.needleLoad}}) {
    EXPECT_EQ(file.enabled, builtIn.enabled);
    EXPECT_DOUBLE_EQ(file.fullLoad, builtIn.fullLoad);
    EXPECT_DOUBLE_EQ(file.onsetFraction, builtIn.onsetFraction);
    EXPECT_EQ(file.color, builtIn.color);
  }
  EXPECT_EQ(c.cues->instrumentColor, d.instrumentColor);
  EXPECT_EQ(c.cues->shaftColor, d.shaftColor);
  EXPECT_EQ(c.cues->needleColor, d.needleColor);
  EXPECT_EQ(c.cues->shapeColor, d.shapeColor);
}

}  // namespace
}  // namespace app
