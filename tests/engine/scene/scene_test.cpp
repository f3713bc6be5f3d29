#include "engine/scene/scene.h"
#include "tests/engine/scene/scene_test_support.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

// Tests run in the project root (suturesim_test), so paths are relative to it.

namespace engine {
namespace {

const std::string kBad = test::kBadScenes;

using test::allErrors;
using test::BadScene;

using test::loadOk;

TEST(scene_loader, EveryShippedSceneLoadsWithoutErrors) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator("assets/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    const SceneLoad load = loadScene(entry.path().string());
    EXPECT_TRUE(load.errors.empty()) << allErrors(load);
    ASSERT_TRUE(load.scene) << entry.path();
    EXPECT_EQ(load.scene->threads.size(), 1u) << entry.path();
    names.push_back(entry.path().stem().string());
  }
  for (const char* expected : {"cantilever", "torsion", "pendulum", "stretch-5n", "stretch-15n", "rupture"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(scene_loader, CantileverValuesReachTheDefinitions) {
  const Scene s = loadOk("assets/scenes/cantilever.yaml");
  EXPECT_EQ(s.name, "cantilever");
  EXPECT_EQ(s.path, "assets/scenes/cantilever.yaml");
  EXPECT_DOUBLE_EQ(s.world.timeStep, 1e-2);
  EXPECT_DOUBLE_EQ(s.duration, 2.0);
  EXPECT_EQ(s.world.gravity, Vec3::Zero());
  EXPECT_TRUE(s.world.solver.quasiStatic);
  ASSERT_EQ(s.threads.size(), 1u);
  const ThreadDef& t = s.threads[0];
  EXPECT_EQ(t.material.name, "vicryl-3-0");
  EXPECT_DOUBLE_EQ(t.material.youngModulus, 7e9);
  EXPECT_DOUBLE_EQ(t.length, 0.05);
  EXPECT_EQ(t.segments, 20);
  ASSERT_EQ(t.clamps.size(), 1u);
  EXPECT_EQ(t.clamps[0].node, 0);
  EXPECT_TRUE(t.clamps[0].position && t.clamps[0].rotation);
  ASSERT_EQ(t.loads.size(), 1u);
  EXPECT_EQ(t.loads[0].node, -1);
  EXPECT_EQ(t.loads[0].force, Vec3(0, 0, -5.369e-4));
}

TEST(scene_loader, EveryKeyOfTheSchemaIsRead) {
  const Scene s = loadOk("tests/engine/scene/good/two_threads.yaml");
  EXPECT_EQ(s.name, "two-threads");
  EXPECT_DOUBLE_EQ(s.world.timeStep, 2e-3);
  EXPECT_DOUBLE_EQ(s.duration, 0.5);
  const SolverSettings& solver = s.world.solver;
  EXPECT_EQ(solver.method, ConstraintSolver::GaussSeidel);
  EXPECT_EQ(solver.maxIterations, 50);
  EXPECT_DOUBLE_EQ(solver.tolerance, 1e-8);
  EXPECT_DOUBLE_EQ(solver.stabilization, 0.5);
  EXPECT_DOUBLE_EQ(solver.dampingMass, 0.1);
  EXPECT_DOUBLE_EQ(solver.dampingStiffness, 1e-4);
  EXPECT_FALSE(solver.quasiStatic);
  EXPECT_FALSE(solver.constraintWork);
  ASSERT_EQ(s.threads.size(), 2u);
  const ThreadDef& a = s.threads[0];
  EXPECT_EQ(a.lengthConstraint, LengthConstraintKind::Chord);
  EXPECT_TRUE(a.compliant);
  ASSERT_EQ(a.clamps.size(), 1u);
  EXPECT_FALSE(a.clamps[0].rotation);
  ASSERT_EQ(a.loads.size(), 1u);
  EXPECT_EQ(a.loads[0].torque, Vec3(0.001, 0, 0));
  EXPECT_DOUBLE_EQ(a.loads[0].rampTime, 0.1);
  const ThreadDef& b = s.threads[1];
  EXPECT_EQ(b.material.name, "paper-vicryl-3-0");
  EXPECT_DOUBLE_EQ(b.material.youngModulus, 1e9);
  EXPECT_DOUBLE_EQ(b.material.ruptureForce, 30);
  EXPECT_DOUBLE_EQ(b.material.diameter, 1.5e-3);
  EXPECT_EQ(b.start, Vec3(0, 0.05, 0));
  EXPECT_EQ(b.direction, Vec3(0, 0, -2));
  EXPECT_EQ(b.lengthConstraint, LengthConstraintKind::None);
  ASSERT_EQ(b.pointMasses.size(), 1u);
  EXPECT_EQ(b.pointMasses[0].node, -2);
  EXPECT_DOUBLE_EQ(b.pointMasses[0].mass, 0.001);
  ASSERT_EQ(b.drives.size(), 1u);
  ASSERT_EQ(b.drives[0].keyframes.size(), 2u);
  EXPECT_DOUBLE_EQ(b.drives[0].keyframes[1].time, 0.5);
  EXPECT_EQ(b.drives[0].keyframes[1].position, Vec3(0, 0.05, 0.01));
}

TEST(scene_overrides, ChangeAnExistingScalar) {
  EXPECT_EQ(loadOk("assets/scenes/torsion.yaml", {"thread.segments=12"}).threads[0].segments, 12);
}

TEST(scene_overrides, ReplaceAListItemOrASequence) {
  const Scene s = loadOk("assets/scenes/stretch-5n.yaml", {"loads.0.force=[0,0,-15]", "gravity.2=-1.5"});
  EXPECT_EQ(s.threads[0].loads[0].force, Vec3(0, 0, -15));
  EXPECT_DOUBLE_EQ(s.threads[0].loads[0].rampTime, 0.2);
  EXPECT_EQ(s.world.gravity, Vec3(0, 0, -1.5));
}

TEST(scene_overrides, AddAKnownLastKey) {
  const Scene s =
      loadOk("assets/scenes/stretch-5n.yaml", {"thread.compliant=true", "solver.method=gauss_seidel",
                                               "thread.material_overrides={young_modulus: 1.0e9}"});
  EXPECT_TRUE(s.threads[0].compliant);
  EXPECT_EQ(s.world.solver.method, ConstraintSolver::GaussSeidel);
  EXPECT_DOUBLE_EQ(s.threads[0].material.youngModulus, 1e9);
  EXPECT_DOUBLE_EQ(s.threads[0].material.diameter, 0.25e-3);
}

TEST(scene_overrides, LaterOverrideWins) {
  EXPECT_EQ(
      loadOk("assets/scenes/torsion.yaml", {"thread.segments=12", "thread.segments=14"}).threads[0].segments,
      14);
}

TEST(scene_overrides, MissingPathIsAnError) {
  for (const std::string o : {"thread.segmnts=12", "solver.method.x=1", "loads.5.force=[0,0,1]",
                              "drives.0.node=1", "loads.x.ramp=1", "solver.foo=1"}) {
    const SceneLoad load = loadScene("assets/scenes/torsion.yaml", {o});
    EXPECT_FALSE(load.scene) << o;
    ASSERT_EQ(load.errors.size(), 1u) << allErrors(load);
    EXPECT_EQ(load.errors[0].file, "--set");
    EXPECT_EQ(load.errors[0].line, 0);
    EXPECT_EQ(load.errors[0].message.rfind(o + ": ", 0), 0u) << load.errors[0].message;
  }
}

TEST(scene_overrides, SuggestsTheKeyMeant) {
  const SceneLoad load = loadScene("assets/scenes/torsion.yaml", {"thread.segmnts=12"});
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_NE(load.errors[0].message.find("did you mean 'segments'"), std::string::npos)
      << load.errors[0].message;
}

TEST(scene_overrides, BadSyntaxIsAnError) {
  EXPECT_FALSE(isOverrideSyntaxValid("thread.segments"));
  EXPECT_FALSE(isOverrideSyntaxValid("=3"));
  EXPECT_FALSE(isOverrideSyntaxValid("thread..segments=3"));
  EXPECT_FALSE(isOverrideSyntaxValid("thread segments=3"));
  EXPECT_TRUE(isOverrideSyntaxValid("loads.0.force=[0, 0, -1]"));
  EXPECT_TRUE(isOverrideSyntaxValid("name="));
  const SceneLoad load = loadScene("assets/scenes/torsion.yaml", {"thread.segments"});
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].file, "--set");
}

TEST(scene_overrides, UnparsableValueIsAnError) {
  const SceneLoad load = loadScene("assets/scenes/torsion.yaml", {"gravity=[0, 0"});
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].file, "--set");
}

// torsion.yaml: line 15 is "  material: vicryl-3-0", 17 "  segments: 10", 23 "  - { node: last, ..."
TEST(scene_overrides, ProblemInAValueIsReportedAtTheKeyItReplaced) {
  const SceneLoad load =
      loadScene("assets/scenes/torsion.yaml", {"thread.segments=abc", "loads.0.torque=[1, x, 0]"});
  ASSERT_EQ(load.errors.size(), 2u) << allErrors(load);
  EXPECT_EQ(load.errors[0].file, "assets/scenes/torsion.yaml");
  EXPECT_EQ(load.errors[0].line, 17);
  EXPECT_EQ(load.errors[0].column, 3);
  EXPECT_NE(load.errors[0].message.find("(set by --set thread.segments=abc)"), std::string::npos);
  EXPECT_EQ(load.errors[1].line, 23);
  EXPECT_EQ(load.errors[1].column, 19);
  EXPECT_NE(load.errors[1].message.find("(set by --set loads.0.torque=[1, x, 0])"), std::string::npos);
}

TEST(scene_overrides, NodeOffTheThreadInAnOverrideIsReportedAtTheKey) {
  const SceneLoad load = loadScene("assets/scenes/torsion.yaml", {"loads=[{node: 99}]"});
  ASSERT_EQ(load.errors.size(), 1u) << allErrors(load);
  EXPECT_EQ(load.errors[0].line, 22);
  EXPECT_EQ(load.errors[0].column, 1);
  EXPECT_NE(load.errors[0].message.find("99"), std::string::npos);
}

class scene_bad_input : public testing::TestWithParam<BadScene> {};

TEST_P(scene_bad_input, IsReportedAtTheOffendingNode) { test::expectReportedAt(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Files, scene_bad_input,
    testing::Values(
        BadScene{kBad + "no_such_file.yaml", 0, 0, "cannot open"},
        BadScene{kBad + "syntax_error.yaml", 4, 7, "YAML syntax error"},
        BadScene{kBad + "unknown_key.yaml", 7, 3, "unknown key 'lenght'"},
        BadScene{kBad + "wrong_type.yaml", 5, 11, "must be a number, got 'abc'"},
        BadScene{kBad + "scalar_for_list.yaml", 7, 8, "loads must be a list"},
        BadScene{kBad + "negative_length.yaml", 4, 11, "thread.length must be positive"},
        BadScene{kBad + "zero_segments.yaml", 5, 13, "thread.segments must be at least 1"},
        BadScene{kBad + "unknown_material.yaml", 3, 13, "unknown material 'catgut-9-0'"},
        BadScene{kBad + "unknown_enum.yaml", 3, 11, "unknown solver.method 'conjugate_gradient'"},
        BadScene{kBad + "node_off_thread.yaml", 8, 13, "loads[0].node 11 is not on the thread"},
        BadScene{kBad + "keyframes_not_increasing.yaml", 11, 10, "must be greater than the previous"},
        BadScene{kBad + "missing_required.yaml", 2, 1, "missing required keys 'duration' and 'thread'"}));

TEST(scene_bad_input, AllProblemsOfAFileAreReportedInFileOrder) {
  const SceneLoad load = loadScene(kBad + "multiple_problems.yaml");
  EXPECT_FALSE(load.scene);
  const std::vector<std::pair<int, int>> expected = {{2, 12}, {3, 11}, {4, 1}, {9, 22}, {11, 13}};
  ASSERT_EQ(load.errors.size(), expected.size()) << allErrors(load);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(load.errors[i].line, expected[i].first) << load.errors[i].str();
    EXPECT_EQ(load.errors[i].column, expected[i].second) << load.errors[i].str();
    EXPECT_FALSE(load.errors[i].message.empty());
  }
}

TEST(scene_bad_input, DirectoryIsNotAScene) {
  const SceneLoad load = loadScene("assets/scenes");
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_FALSE(load.scene);
}

}  // namespace
}  // namespace engine
