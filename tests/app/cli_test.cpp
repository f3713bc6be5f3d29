#include "app/cli.h"
#include "tests/app/process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

// Tests run in the project root (suturesim_test); SUTURESIM_BINARY is the built executable.

namespace app {
namespace {

namespace fs = std::filesystem;

CliOptions parseOk(const std::vector<std::string>& args) {
  const CliParse p = parseCli(args);
  EXPECT_TRUE(p.error.empty()) << p.error;
  EXPECT_TRUE(p.options.has_value());
  return p.options.value_or(CliOptions{});
}

std::string parseError(const std::vector<std::string>& args) {
  const CliParse p = parseCli(args);
  EXPECT_FALSE(p.options.has_value());
  EXPECT_EQ(p.error.find('\n'), std::string::npos) << p.error;
  return p.error;
}

TEST(cli_parse, RunWithEveryOption) {
  const CliOptions o = parseOk({"run", "scene.yaml", "--duration", "0.5", "--report", "out.json", "--set",
                                "thread.segments=12", "--set=loads.0.force=[0,0,-15]"});
  EXPECT_EQ(o.command, Command::Run);
  EXPECT_EQ(o.scene, "scene.yaml");
  ASSERT_TRUE(o.duration);
  EXPECT_DOUBLE_EQ(*o.duration, 0.5);
  EXPECT_EQ(o.report, "out.json");
  EXPECT_EQ(o.overrides, (std::vector<std::string>{"thread.segments=12", "loads.0.force=[0,0,-15]"}));
}

TEST(cli_parse, OptionsMayComeBeforeTheScene) {
  const CliOptions o = parseOk({"validate", "--set", "duration=2", "scene.yaml"});
  EXPECT_EQ(o.command, Command::Validate);
  EXPECT_EQ(o.scene, "scene.yaml");
  EXPECT_FALSE(o.duration);
}

TEST(cli_parse, HelpAndVersion) {
  EXPECT_EQ(parseOk({"--help"}).command, Command::Help);
  EXPECT_EQ(parseOk({"-h"}).command, Command::Help);
  EXPECT_EQ(parseOk({"run", "--help"}).command, Command::Help);
  EXPECT_EQ(parseOk({"--version"}).command, Command::Version);
}

TEST(cli_parse, ErrorsAreOneLine) {
  EXPECT_NE(parseError({}).find("missing command"), std::string::npos);
  EXPECT_NE(parseError({"replay", "x.rec"}).find("unknown command 'replay'"), std::string::npos);
  EXPECT_NE(parseError({"--frobnicate"}).find("unknown option"), std::string::npos);
  EXPECT_NE(parseError({"run"}).find("missing the SCENE"), std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "b.yaml"}).find("unexpected argument 'b.yaml'"), std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "--duration", "abc"}).find("--duration 'abc'"), std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "--duration", "-1"}).find("--duration '-1'"), std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "--duration"}).find("needs a value"), std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "--set", "thread.segments"}).find("key=value"), std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "--set", "a..b=1"}).find("empty key"), std::string::npos);
  EXPECT_NE(parseError({"validate", "a.yaml", "--report", "r.json"}).find("only for 'run'"),
            std::string::npos);
  EXPECT_NE(parseError({"run", "a.yaml", "--record", "r.rec"}).find("unknown option '--record'"),
            std::string::npos);
}

using testing_process::readFile;
using testing_process::Result;

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

// A fresh directory for the test's files, removed afterwards.
class cli_binary : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("suturesim-cli-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the executable with the arguments (shell words), capturing stdout and stderr.
  Result run(const std::string& args) const {
    return testing_process::run(std::string("'") + SUTURESIM_BINARY + "' " + args, dir_);
  }

  fs::path dir_;
};

TEST_F(cli_binary, RunWritesTheReport) {
  const fs::path report = dir_ / "torsion.json";
  const Result r = run("run assets/scenes/torsion.yaml --duration 0.05 --report '" + report.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("torsion: 5 steps"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(report));
  const std::string json = readFile(report);
  for (const char* key : {"\"wall_time_per_step_ms\"", "\"final_max_elongation\"", "\"median\"", "\"p99\"",
                          "\"max_elongation\"", "\"nan_count\"", "\"breaks\"", "\"threads\"", "\"energy\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(json.find("\"steps\": 5,"), std::string::npos);
  EXPECT_NE(json.find("\"scene_file\": \"assets/scenes/torsion.yaml\""), std::string::npos);
  EXPECT_EQ(json.back(), '\n');
  // Only the report: no temporary file left behind.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.path().extension() == ".json" ? 1 : 0;
  EXPECT_EQ(files, 1);
}

TEST_F(cli_binary, RunAcceptsOverrides) {
  const fs::path report = dir_ / "r.json";
  const Result r = run("run assets/scenes/torsion.yaml --duration 0.02 --set thread.segments=4 --report '" +
                       report.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(readFile(report).find("\"segments\": [4]"), std::string::npos);
}

TEST_F(cli_binary, RunIntoAMissingDirectoryFailsBeforeRunning) {
  const Result r = run("run assets/scenes/torsion.yaml --report '" + (dir_ / "no" / "r.json").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(cli_binary, ValidateGoodScene) {
  const Result r = run("validate assets/scenes/torsion.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "assets/scenes/torsion.yaml: ok (10 segments, duration 1 s)\n");
  const Result s = run("validate assets/scenes/torsion.yaml --set thread.segments=12 --set duration=0.25");
  EXPECT_EQ(s.out, "assets/scenes/torsion.yaml: ok (12 segments, duration 0.25 s)\n");
}

// The first error line of `validate` and `run` on each malformed scene.
TEST_F(cli_binary, BadScenesExitWithTwoAndFileLineColumn) {
  const std::string bad = "tests/engine/scene/bad/";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"no_such_file.yaml", "no_such_file.yaml: cannot open scene file"},
      {"syntax_error.yaml", "syntax_error.yaml:4:7: YAML syntax error"},
      {"unknown_key.yaml", "unknown_key.yaml:7:3: unknown key 'lenght'"},
      {"wrong_type.yaml", "wrong_type.yaml:5:11: thread.length must be a number"},
      {"scalar_for_list.yaml", "scalar_for_list.yaml:7:8: loads must be a list"},
      {"negative_length.yaml", "negative_length.yaml:4:11: thread.length must be positive"},
      {"zero_segments.yaml", "zero_segments.yaml:5:13: thread.segments must be at least 1"},
      {"unknown_material.yaml", "unknown_material.yaml:3:13: unknown material 'catgut-9-0'"},
      {"unknown_enum.yaml", "unknown_enum.yaml:3:11: unknown solver.method"},
      {"node_off_thread.yaml", "node_off_thread.yaml:8:13: loads[0].node 11 is not on the thread"},
      {"keyframes_not_increasing.yaml", "keyframes_not_increasing.yaml:11:10: drives[0].keyframes[2] time"},
  };
  for (const auto& [file, expected] : cases) {
    for (const char* command : {"validate", "run"}) {
      const Result r = run(std::string(command) + " " + bad + file);
      EXPECT_EQ(r.status, 2) << command << " " << file;
      EXPECT_EQ(r.err.rfind(bad + expected, 0), 0u) << command << " " << file << ": " << r.err;
      EXPECT_EQ(lineCount(r.err), 1) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
}

TEST_F(cli_binary, ValidatePrintsEveryProblem) {
  const Result r = run("validate tests/engine/scene/bad/multiple_problems.yaml --set thread.segmnts=3");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lineCount(r.err), 6) << r.err;
  EXPECT_EQ(r.err.rfind("--set: thread.segmnts=3: ", 0), 0u) << r.err;
  const std::string file = "tests/engine/scene/bad/multiple_problems.yaml:";
  for (const char* at : {"2:12: ", "3:11: ", "4:1: ", "9:22: ", "11:13: "})
    EXPECT_NE(r.err.find(file + at), std::string::npos) << at << "\n" << r.err;
}

TEST_F(cli_binary, BadCommandLinesExitWithTwoAndOneLine) {
  for (const std::string args :
       {"", "frobnicate", "run", "validate", "run assets/scenes/torsion.yaml --duration abc",
        "run assets/scenes/torsion.yaml --set thread.segments",
        "validate assets/scenes/torsion.yaml --set =3"}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(lineCount(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("suturesim: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(cli_binary, OverrideOfAMissingPathExitsWithTwo) {
  const Result r = run("validate assets/scenes/torsion.yaml --set thread.nothing=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("--set: thread.nothing=1: ", 0), 0u) << r.err;
}

TEST_F(cli_binary, HelpListsOnlyWhatExists) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("run SCENE"), std::string::npos);
  EXPECT_NE(r.out.find("validate SCENE"), std::string::npos);
  EXPECT_EQ(r.out.find("replay"), std::string::npos);
  EXPECT_NE(r.out.find("bench [--quick]"), std::string::npos);
  EXPECT_EQ(run("-h").out, r.out);
}

TEST_F(cli_binary, Version) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("suturesim ", 0), 0u) << r.out;
  EXPECT_EQ(lineCount(r.out), 1);
}

}  // namespace
}  // namespace app
