// Damaged YAML never crashes a loader: every variant of a good file with bytes changed, dropped
// or duplicated loads or gives errors, each with a message.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "exercises/frs_dome_knot/config.h"
#include "exercises/frs_dome_knot/dome_geometry.h"
#include "exercises/trajectory.h"
#include "tests/exercises/test_support.h"

namespace exercises {
namespace {

// A deterministic damaged copy of `text`.
std::string damage(const std::string& text, std::mt19937& rng) {
  std::string s = text;
  const char kBytes[] = "-:[]{},#&*!|>'\"%@` \n\t0.e9xyz";
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 4) {
      case 0:
        s[at] = kBytes[rng() % (sizeof kBytes - 1)];
        break;
      case 1:
        s.erase(at, 1 + rng() % 8);
        break;
      case 2:
        s.insert(at, s.substr(rng() % s.size(), 1 + rng() % 12));
        break;
      default:
        s[at] = static_cast<char>(rng() % 256);
        break;
    }
  }
  return s;
}

void expectMessages(const std::vector<engine::ConfigError>& errors) {
  for (const engine::ConfigError& e : errors) EXPECT_FALSE(e.message.empty()) << e.str();
}

TEST(MalformedInput, Trajectories) {
  const std::string good = test::readText("assets/trajectories/pendulum-lift.yaml");
  ASSERT_FALSE(good.empty());
  std::mt19937 rng(12345);
  for (int i = 0; i < 400; ++i) {
    const std::string text = damage(good, rng);
    const TrajectoryLoad load = parseTrajectory(text, "t.yaml");
    EXPECT_EQ(load.trajectory.has_value(), load.errors.empty());
    expectMessages(load.errors);
    // A trajectory that loads samples to finite targets.
    if (load.trajectory)
      for (double t = -1; t < 3; t += 0.37)
        for (int k = 0; k < kInstrumentCount; ++k)
          if (load.trajectory->has(static_cast<Instrument>(k))) {
            const InstrumentTarget s = load.trajectory->sample(static_cast<Instrument>(k), t);
            EXPECT_TRUE(s.position.allFinite() && s.orientation.coeffs().allFinite() && std::isfinite(s.jaw)) << text;
          }
  }
}

TEST(MalformedInput, ExerciseConfigsAndGeometry) {
  const test::TempDir dir;
  dir.write("assets/materials.yaml", test::readText("assets/materials.yaml"));
  dir.write("assets/needles.yaml", test::readText("assets/needles.yaml"));
  const std::string geometry = test::readText("assets/meshes/frs-dome/geometry.yaml");
  const std::string config = test::readText("assets/exercises/frs-dome-knot.yaml");
  std::mt19937 rng(777);
  for (int i = 0; i < 150; ++i) {
    dir.write("assets/meshes/frs-dome/geometry.yaml", i % 2 == 0 ? geometry : damage(geometry, rng));
    const std::string file = dir.write("assets/exercises/x.yaml", damage(config, rng));
    const FrsDomeKnotLoad load = loadFrsDomeKnotConfig(file);
    EXPECT_EQ(load.config.has_value(), load.errors.empty());
    expectMessages(load.errors);
    const DomeGeometryLoad g = loadDomeGeometry(dir.path("assets/meshes/frs-dome/geometry.yaml"));
    EXPECT_EQ(g.geometry.has_value(), g.errors.empty());
    expectMessages(g.errors);
  }
}

}  // namespace
}  // namespace exercises
