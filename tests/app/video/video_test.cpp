// suturesim run --headless --video / --screenshot, through the built executable; the MP4 is
// read back with ffprobe.

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "../process.h"
#include "app/render/image.h"
#include "app/video/frame_clock.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using testing_process::Result;

class headless_video : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("suturesim-video-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result suturesim(const std::string& args, const std::string& env = "") const {
    return testing_process::run(env + " '" + SUTURESIM_BINARY + "' " + args, dir_);
  }
  fs::path dir_;
};

TEST(frame_clock, FramesCoverTheSimulatedTime) {
  EXPECT_EQ(videoFrameCount(2.0, 30), 60);
  EXPECT_EQ(videoFrameCount(1.0, 24), 24);
  EXPECT_DOUBLE_EQ(videoFrameTime(0, 30), 0.0);
  EXPECT_DOUBLE_EQ(videoFrameTime(30, 30), 1.0);
}

TEST_F(headless_video, TwoSecondsGiveAnH264FileOfTheRequestedFramesAndSize) {
  const fs::path video = dir_ / "pendulum.mp4";
  const Result r = suturesim("run assets/scenes/pendulum.yaml --headless --duration 2 --video '" + video.string() +
                             "' --fps 30 --size 320x240");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("video: " + video.string() + " (60 frames, 320x240"), std::string::npos) << r.out;
  const Result probe = testing_process::run(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of default=noprint_wrappers=1 '" +
          video.string() + "'",
      dir_);
  ASSERT_EQ(probe.status, 0) << probe.err;
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("width=320"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("height=240"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("r_frame_rate=30/1"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("nb_read_frames=60"), std::string::npos) << probe.out;
}

TEST_F(headless_video, ScreenshotAtATime) {
  const fs::path png = dir_ / "shot.png";
  const Result r = suturesim("run assets/scenes/pendulum.yaml --headless --duration 0.2 --screenshot '" + png.string() +
                             "' --at 0.1 --size 160x90");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("(t = 0.1 s)"), std::string::npos) << r.out;
  const Image image = readPng(png.string());
  EXPECT_EQ(image.width, 160);
  EXPECT_EQ(image.height, 90);
}

// Bad input: exit 2 with one line; a missing ffmpeg is a failed run: exit 1 with one line.
TEST_F(headless_video, ErrorsAreOneLineWithTheirExitStatus) {
  struct Case {
    std::string args, env, expect;
    int status;
  };
  const std::string scene = "run assets/scenes/pendulum.yaml --headless --duration 0.05 ";
  const Case cases[] = {
      {scene + "--video out.mp4 --size 321x240", "", "--size '321x240'", 2},
      {scene + "--video out.mp4 --size big", "", "--size 'big'", 2},
      {scene + "--video /nonexistent-dir/out.mp4", "", "directory '/nonexistent-dir' does not exist", 2},
      {scene + "--video '" + dir_.string() + "'", "", "is a directory", 2},
      {scene + "--screenshot x.png --at 5", "", "--at 5 is after the end", 2},
      {scene + "--at 0.1", "", "--at needs --screenshot", 2},
      {scene + "--fps 0 --video x.mp4", "", "--fps '0'", 2},
      {scene + "--video '" + (dir_ / "v.mp4").string() + "'", "SUTURESIM_FFMPEG=/nonexistent/ffmpeg",
       "cannot find the ffmpeg program", 1},
  };
  for (const Case& c : cases) {
    const Result r = suturesim(c.args, c.env);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace app
