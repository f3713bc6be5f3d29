#include "engine/scene/config_error.h"

#include <gtest/gtest.h>

namespace engine {
namespace {

TEST(scene_config_error, StrGivesFileLineColumnMessage) {
  EXPECT_EQ((ConfigError{"a.yaml", 3, 7, "thread.length must be positive"}).str(),
            "a.yaml:3:7: thread.length must be positive");
}

TEST(scene_config_error, StrLeavesOutAMissingPosition) {
  EXPECT_EQ((ConfigError{"--set", 0, 0, "x=1: the scene has no key 'x'"}).str(),
            "--set: x=1: the scene has no key 'x'");
}

}  // namespace
}  // namespace engine
