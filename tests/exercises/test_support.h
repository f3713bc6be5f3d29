#pragma once
// Shared by the exercise tests: temporary files and error checks.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/scene/config_error.h"

namespace exercises::test {

inline std::string allErrors(const std::vector<engine::ConfigError>& errors) {
  std::string s;
  for (const engine::ConfigError& e : errors) s += e.str() + "\n";
  return s;
}

// The only error is at line:column of `file` and its message contains `fragment`.
inline void expectSingleError(const std::vector<engine::ConfigError>& errors, const std::string& file, int line,
                              int column, const std::string& fragment) {
  ASSERT_EQ(errors.size(), 1u) << allErrors(errors);
  const engine::ConfigError& e = errors[0];
  EXPECT_EQ(e.file, file);
  EXPECT_EQ(e.line, line) << e.str();
  EXPECT_EQ(e.column, column) << e.str();
  EXPECT_NE(e.message.find(fragment), std::string::npos) << e.str();
}

// A directory of its own for one test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The pid keeps concurrent runs of the suite (other build trees) apart.
    path_ = std::filesystem::temp_directory_path() / ("suturesim_" + std::string(info->test_suite_name()) + "_" +
                                                      info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` to `name` in the directory and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace exercises::test
