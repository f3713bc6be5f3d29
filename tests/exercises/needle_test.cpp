#include "exercises/needle.h"

#include <gtest/gtest.h>

#include "tests/exercises/test_support.h"

namespace exercises {
namespace {

TEST(Needle, Sh1FromThePresets) {
  const NeedlesLoad load = loadNeedles("assets/needles.yaml");
  ASSERT_TRUE(load.library) << test::allErrors(load.errors);
  const NeedleDef* sh1 = load.library->find("SH-1");
  ASSERT_NE(sh1, nullptr);
  // CSV row needle_SH1: 22 mm half circle, r = 7.0 mm, chord 14.0 mm.
  EXPECT_NEAR(sh1->radius(), 7.0e-3, 0.05e-3);
  EXPECT_NEAR(sh1->chord(), 14.0e-3, 0.05e-3);
  EXPECT_DOUBLE_EQ(sh1->arcAngle(), engine::kPi);
  EXPECT_DOUBLE_EQ(sh1->wireDiameter, 0.4e-3);
  EXPECT_EQ(load.library->namesText(), "SH-1");
}

TEST(Needle, FoundNearAConfig) {
  EXPECT_EQ(findNeedlesFile("assets/exercises/frs-dome-knot.yaml"), "assets/needles.yaml");
}

TEST(Needle, Errors) {
  const test::TempDir dir;
  const std::string file = dir.write("n.yaml", "X-1:\n  length: 0.02\n  circle_fraction: 1.5\n  wire_diameter: 4e-4\n");
  test::expectSingleError(loadNeedles(file).errors, file, 3, 20, "circle_fraction must be between 0 and 1");
  const std::string missing = dir.write("m.yaml", "X-1:\n  length: 0.02\n");
  test::expectSingleError(loadNeedles(missing).errors, missing, 2, 3,
                          "missing required keys 'circle_fraction' and 'wire_diameter' in needle 'X-1'");
}

}  // namespace
}  // namespace exercises
