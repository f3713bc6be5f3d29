#pragma once
// Shared by the scene tests: a malformed scene file and where its one error must be reported.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "engine/scene/scene.h"

namespace engine::test {

inline const std::string kBadScenes = "tests/engine/scene/bad/";

inline std::string allErrors(const SceneLoad& load) {
  std::string s;
  for (const ConfigError& e : load.errors) s += e.str() + "\n";
  return s;
}

struct BadScene {
  std::string file;
  int line;
  int column;
  std::string fragment;  ///< part of the message
};

inline void PrintTo(const BadScene& b, std::ostream* os) { *os << b.file; }

// The file fails to load with exactly one error, at the expected line:column.
inline void expectReportedAt(const BadScene& bad) {
  const SceneLoad load = loadScene(bad.file);
  EXPECT_FALSE(load.scene);
  ASSERT_EQ(load.errors.size(), 1u) << allErrors(load);
  const ConfigError& e = load.errors[0];
  EXPECT_EQ(e.file, bad.file);
  EXPECT_EQ(e.line, bad.line) << e.str();
  EXPECT_EQ(e.column, bad.column) << e.str();
  EXPECT_NE(e.message.find(bad.fragment), std::string::npos) << e.str();
}

}  // namespace engine::test
