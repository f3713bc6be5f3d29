// The trainer's window under Xvfb: it opens with a display, draws frames with the ImGui panel,
// writes a screenshot on request and exits cleanly. Without Xvfb this test fails (CI installs
// xvfb through tools/setup.sh); it does not skip.

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "../process.h"
#include "app/render/image.h"

namespace app {
namespace {

namespace fs = std::filesystem;

bool onPath(const std::string& program) {
  return testing_process::run("command -v " + program + " >/dev/null", fs::temp_directory_path()).status == 0;
}

TEST(window, OpensUnderXvfbDrawsThePanelTakesAScreenshotAndExits) {
  ASSERT_TRUE(onPath("xvfb-run") && onPath("Xvfb"))
      << "xvfb-run / Xvfb not found: install the Debian packages xvfb and xauth (tools/setup.sh does)";
  const fs::path dir = fs::temp_directory_path() / ("suturesim-window-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path png = dir / "window.png", report = dir / "report.json";
  const testing_process::Result r = testing_process::run(
      "xvfb-run -a -s '-screen 0 1024x768x24' '" + std::string(SUTURESIM_BINARY) +
          "' run assets/scenes/pendulum.yaml --frames 12 --size 640x360 --screenshot '" + png.string() +
          "' --report '" + report.string() + "' --record '" + (dir / "session.rec").string() + "'",
      dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("running headless"), std::string::npos) << "the window did not open: " << r.err;
  EXPECT_NE(r.out.find("frame 12)"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(report));
  // The window's session is recorded and its recording replays with every hash matching.
  EXPECT_NE(r.out.find("recording: "), std::string::npos) << r.out;
  const testing_process::Result replay = testing_process::run(
      "'" + std::string(SUTURESIM_BINARY) + "' replay '" + (dir / "session.rec").string() + "' --verify", dir);
  EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
  const Image image = readPng(png.string());
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 360);
  // The panel sits at the top left (12, 12): its title bar and text differ from the backdrop,
  // which is a smooth gradient there.
  int distinct = 0;
  const std::uint8_t* backdrop = image.at(630, 20);
  for (int y = 14; y < 120; ++y)
    for (int x = 14; x < 300; ++x) {
      const std::uint8_t* c = image.at(x, y);
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(static_cast<int>(c[k]) - static_cast<int>(backdrop[k])));
      distinct += d > 40 ? 1 : 0;
    }
  EXPECT_GT(distinct, 1000) << "no ImGui panel in the screenshot";
  fs::remove_all(dir);
}

// The FRS dome knot exercise in the window: its engine instruments step in the physics thread,
// the report written on close has the exercise's state, and the window's recording replays
// headless through the exercise with every hash matching.
TEST(window, RunsTheExerciseAndRecordsIt) {
  ASSERT_TRUE(onPath("xvfb-run") && onPath("Xvfb")) << "xvfb-run / Xvfb not found (tools/setup.sh installs them)";
  const fs::path dir = fs::temp_directory_path() / ("suturesim-window-exercise-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path report = dir / "report.json", rec = dir / "session.rec";
  const testing_process::Result r = testing_process::run(
      "xvfb-run -a -s '-screen 0 1024x768x24' '" + std::string(SUTURESIM_BINARY) +
          "' run frs-dome-knot --frames 8 --size 320x180 --report '" + report.string() + "' --record '" +
          rec.string() + "'",
      dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("running headless"), std::string::npos) << "the window did not open: " << r.err;
  EXPECT_NE(r.out.find("exercise: threaded, through both eyelets"), std::string::npos) << r.out;
  const std::string json = testing_process::readFile(report);
  EXPECT_NE(json.find("\"exercise\": {"), std::string::npos);
  EXPECT_NE(json.find("\"name\": \"frs-dome-knot\""), std::string::npos);
  const testing_process::Result replay = testing_process::run(
      "'" + std::string(SUTURESIM_BINARY) + "' replay '" + rec.string() + "' --verify", dir);
  EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("exercise: threaded"), std::string::npos) << replay.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace app
