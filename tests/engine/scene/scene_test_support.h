#pragma once
// Shared by the scene tests: loading a good scene, and checking where a bad one's error is.

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace engine::test {

inline const std::string kBadScenes = "tests/engine/scene/bad/";

inline std::string allErrors(const SceneLoad& load) {
  std::string s;
  for (const ConfigError& e : load.errors) s += e.str() + "\n";
  return s;
}

// Loads a scene that must have no problem.
inline Scene loadOk(const std::string& path, const std::vector<std::string>& overrides = {}) {
  const SceneLoad load = loadScene(path, overrides);
  EXPECT_TRUE(load.errors.empty()) << allErrors(load);
  EXPECT_TRUE(load.scene.has_value());
  return load.scene.value_or(Scene{});
}

// The load failed with exactly one error, at file:line:column, its message containing `fragment`.
inline void expectSingleError(const SceneLoad& load, const std::string& file, int line, int column,
                              const std::string& fragment) {
  EXPECT_FALSE(load.scene);
  ASSERT_EQ(load.errors.size(), 1u) << allErrors(load);
  const ConfigError& e = load.errors[0];
  EXPECT_EQ(e.file, file);
  EXPECT_EQ(e.line, line) << e.str();
  EXPECT_EQ(e.column, column) << e.str();
  EXPECT_NE(e.message.find(fragment), std::string::npos) << e.str();
}

struct BadScene {
  std::string file;
  int line;
  int column;
  std::string fragment;  ///< part of the message
};

inline void PrintTo(const BadScene& b, std::ostream* os) { *os << b.file; }

inline void expectReportedAt(const BadScene& bad) {
  expectSingleError(loadScene(bad.file), bad.file, bad.line, bad.column, bad.fragment);
}

}  // namespace engine::test
