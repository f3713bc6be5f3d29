// The FRS dome knot exercise through the executable: runs, recordings and their replays, bad input.

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/render/image.h"
#include "exercises/recording.h"
#include "tests/app/process.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using testing_process::readFile;
using testing_process::Result;

class exercise_cli : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("suturesim-exercise-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const std::string& args) const {
    return testing_process::run(std::string("'") + SUTURESIM_BINARY + "' " + args, dir_);
  }
  // A file in the test's directory, quoted for the shell.
  std::string path(const std::string& name) const {
    std::string quoted = "'";
    quoted += (dir_ / name).string();
    quoted += "'";
    return quoted;
  }
  fs::path dir_;
};

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

// The instruments at rest for 1.2 s (the thread settles in the eyelets): a recording whose state
// hashes the replay reproduces, with the same exercise state; cut short, --verify fails.
TEST_F(exercise_cli, RestingRecordingReplays) {
  const Result r = run("run frs-dome-knot --headless --duration 1.2 --record " + path("a.rec") + " --report " +
                       path("a.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("exercise: threaded, through both eyelets, knot none (0 throws)"), std::string::npos) << r.out;
  const Result ok = run("replay " + path("a.rec") + " --verify --report " + path("b.json"));
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("replay: 1200 steps (t = 1.200 s), 2 of 2 state hashes match"), std::string::npos) << ok.out;
  // Run and replay report the same exercise state.
  const auto exerciseOf = [](const std::string& json) {
    const std::size_t at = json.find("\"exercise\"");
    return at == std::string::npos ? std::string() : json.substr(at, json.find("\"failure\"") - at);
  };
  const std::string a = exerciseOf(readFile(dir_ / "a.json"));
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, exerciseOf(readFile(dir_ / "b.json")));
  EXPECT_NE(a.find("\"phase\": \"threaded\""), std::string::npos) << a;

  // Cut inside the last chunk: the first second replays and matches, --verify fails; cut in
  // the header: nothing to replay, exit 2.
  const std::string bytes = readFile(dir_ / "a.rec");
  ASSERT_GT(bytes.size(), 200u);
  std::ofstream(dir_ / "cut.rec", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 200));
  const Result cut = run("replay " + path("cut.rec") + " --verify");
  EXPECT_EQ(cut.status, 1);
  EXPECT_NE(cut.out.find("1000 steps (t = 1.000 s), 1 of 1 state hashes match"), std::string::npos) << cut.out;
  EXPECT_NE(cut.err.find("valid up to step 1000 (t = 1.000 s)"), std::string::npos) << cut.err;
  std::ofstream(dir_ / "head.rec", std::ios::binary).write(bytes.data(), 40);
  const Result head = run("replay " + path("head.rec") + " --verify");
  EXPECT_EQ(head.status, 2);
  EXPECT_NE(head.err.find("head.rec: byte"), std::string::npos) << head.err;
}

// The shipped recording (the whole of assets/trajectories/frs-dome-knot-first-throw.yaml, with
// its --set thread.segments=120) replays with every hash, and its report holds what the physics
// did, measured when it was recorded: the right driver holds the needle, the left driver grasps
// the left tail once, winds it round the long strand and turns its jaws out of the wraps, and
// the recogniser reads a left-handed half knot through both eyelets, not yet tight; the thread
// never breaks. About a minute.
TEST_F(exercise_cli, ShippedRecordingReplaysWithItsMeasuredOutcome) {
  const std::string rec = "assets/recordings/frs-dome-knot-first-throw.rec";
  const Result r = run("replay " + rec + " --headless --verify --report " + path("r.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("replay: 15200 steps (t = 15.200 s), 16 of 16 state hashes match"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const std::string json = readFile(dir_ / "r.json");
  for (const char* fragment :
       {"\"phase\": \"throwing\"", "\"threaded\": true", "\"class\": \"half knot\"", "\"double\": false, \"handedness\": \"left\"",
        "\"tight\": false", "\"loops\": 0\n", "\"complete\": false", "\"ruptures\": 0", "\"breakages\": 0", "\"breaks\": []",
        "\"grasps\": {\"left_driver\": 1, \"right_driver\": 1, \"scissors\": 0}", "\"drops\": {\"left_driver\": 0",
        "\"total\": 0,", "\"needle_bends\": 0", "\"diverged_steps\": 0", "\"solver_failures\": 0"})
    EXPECT_NE(json.find(fragment), std::string::npos) << fragment << "\n" << json.substr(0, 4000);
  // The events (KnotRules::throwHoldTime): threaded, then the throw and its class once held for
  // 0.5 s (read from 8.60 s); every reading taken as it came, the flicker made 27 (measured on
  // the session before its spiral was lowered).
  std::vector<std::string> kinds;
  for (std::size_t at = json.find("\"kind\": \""); at != std::string::npos; at = json.find("\"kind\": \"", at + 1))
    kinds.push_back(json.substr(at + 9, json.find('"', at + 9) - at - 9));
  EXPECT_EQ(kinds, (std::vector<std::string>{"threaded", "throw-tied", "knot-class"}));
  EXPECT_NE(json.find("(read since 8.60 s)"), std::string::npos);
  const auto number = [&](const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 4));
  };
  // A replay is exact: equal to all digits printed when recorded.
  EXPECT_NEAR(number("turns"), 1.310178, 1e-6);
  EXPECT_NEAR(number("max_tension"), 0.392944, 1e-6);
  // The strand stood up from the right eyelet and the tail wound round it draw the eyelets 2.1 mm
  // together from their 21.78 mm.
  EXPECT_NEAR(number("eyelet_gap"), 0.019684, 1e-6);
  const std::string pathKey = "\"path_length\": {\"left_driver\": ";
  const std::size_t path = json.find(pathKey);
  ASSERT_NE(path, std::string::npos);
  EXPECT_NEAR(std::stod(json.substr(path + pathKey.size())), 0.231443, 1e-6);
}

// One target frame changed while the right driver holds the needle and pulls the thread through
// the eyelets (step 800 of the shipped recording, 1 mm higher): the thread moves differently, the
// hash after the first second differs, and --verify names that step.
TEST_F(exercise_cli, OneChangedFrameChangesTheHash) {
  exercises::Recording rec = *exercises::readRecordingFile("assets/recordings/frs-dome-knot-first-throw.rec").recording;
  {
    exercises::RecordingWriter w((dir_ / "changed.rec").string(), rec.header);
    for (std::size_t i = 0; i < rec.steps.size(); ++i) {
      exercises::InstrumentTargets t = rec.steps[i];
      if (i == 800) t[1].position.z() += 1e-3;
      const std::size_t chunk = i / 1000;
      w.addStep(t, [&] { return rec.hashes[chunk].hash; });
    }
    ASSERT_TRUE(w.finish(rec.hashes.back().hash)) << w.error();
  }
  const Result changed = run("replay " + path("changed.rec") + " --verify");
  EXPECT_EQ(changed.status, 1);
  EXPECT_NE(changed.err.find("replay diverged at step 1000 (t = 1.000 s)"), std::string::npos) << changed.err;
  EXPECT_EQ(lineCount(changed.err), 1) << changed.err;
}

// The config's cues block reaches the headless renderer (its tension threshold; the two forces go
// through the same withExerciseWarnings call): with cues.tension_warning at 1e-9 of the rupture
// force the resting thread's tension (up to 9e-5 N of 17.4 N, 5e-6) is past it and the thread is
// drawn in the warning yellow (1.00, 0.84, 0.10; lit on screen about (153, 169, 61)); at the
// shipped 0.5 no pixel is that yellow.
TEST_F(exercise_cli, ConfigCuesReachTheRenderer) {
  const auto yellowPixels = [&](const std::string& warning) {
    const std::string png = "cue-" + warning + ".png";
    const Result r = run("run frs-dome-knot --headless --duration 0.05 --size 320x180 --set cues.tension_warning=" +
                         warning + " --screenshot " + path(png));
    EXPECT_EQ(r.status, 0) << r.err;
    const app::Image image = app::readPng((dir_ / png).string());
    EXPECT_EQ(image.width, 320);
    int n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.at(x, y);
        if (p[0] > 130 && p[1] > 130 && p[2] < 90) ++n;
      }
    return n;
  };
  EXPECT_EQ(yellowPixels("0.5"), 0);
  // Measured 121 pixels (within 150, 120, 100): the left half of the thread, 2 pixels wide.
  EXPECT_GT(yellowPixels("1e-9"), 50);
}

// replay --video renders the exercise headless as run --video does: round(T fps) frames.
TEST_F(exercise_cli, ReplayWritesAVideo) {
  ASSERT_EQ(run("run frs-dome-knot --headless --duration 0.2 --record " + path("v.rec")).status, 0);
  const Result v = run("replay " + path("v.rec") + " --verify --video " + path("v.mp4") + " --size 160x96 --fps 10");
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.out.find("video: " + (dir_ / "v.mp4").string() + " (2 frames, 160x96, 10 fps)"), std::string::npos)
      << v.out;
  EXPECT_GT(fs::file_size(dir_ / "v.mp4"), 100u);
}

// Bad input: one line naming the file, line and column (or the recording's byte), exit 2.
TEST_F(exercise_cli, BadInputIsOneClearLine) {
  std::ofstream(dir_ / "unknown.yaml") << "keyframes:\n"
                                          "  - {time: 0, instrument: needle_holder, position: [0, 0, 0.1],\n"
                                          "     orientation: {axis: [0, 0, 1], angle: 0}, jaw: 0.6}\n";
  const Result unknown = run("run frs-dome-knot --headless --script " + path("unknown.yaml"));
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown.yaml:2:27: unknown keyframes[0].instrument 'needle_holder'"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("needle_holder"), std::string::npos) << unknown.err;
  EXPECT_EQ(lineCount(unknown.err), 1) << unknown.err;

  const Result field = run("run frs-dome-knot --headless --set thread.lenght=0.1");
  EXPECT_EQ(field.status, 2);
  EXPECT_NE(field.err.find("'thread' has no key 'lenght' (did you mean 'length'?)"), std::string::npos) << field.err;

  const Result type = run("run frs-dome-knot --headless --set time_limit=soon");
  EXPECT_EQ(type.status, 2);
  EXPECT_NE(type.err.find("assets/exercises/frs-dome-knot.yaml:14:1: time_limit must be a number, got 'soon'"),
            std::string::npos)
      << type.err;

  const Result damping = run("run frs-dome-knot --headless --set damping_stiffness=-1");
  EXPECT_EQ(damping.status, 2);
  EXPECT_NE(damping.err.find("frs-dome-knot.yaml:11:1: damping_stiffness must not be negative, got '-1'"), std::string::npos)
      << damping.err;
  EXPECT_EQ(lineCount(damping.err), 1) << damping.err;
}

}  // namespace
}  // namespace app
