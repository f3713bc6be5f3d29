#include "app/run_report.h"

#include <cmath>

#include <gtest/gtest.h>

namespace app {
namespace {

engine::Scene oneThreadScene() {
  engine::Scene scene;
  scene.name = "test";
  scene.path = "test.yaml";
  engine::ThreadDef def;
  def.segments = 4;
  scene.threads.push_back(def);
  return scene;
}

TEST(cli_run_report, WallTimeStatistics) {
  const WallTimeStats odd = wallTimeStats({3, 1, 2});
  EXPECT_DOUBLE_EQ(odd.median, 2);
  EXPECT_DOUBLE_EQ(odd.mean, 2);
  EXPECT_DOUBLE_EQ(odd.p99, 3);
  const WallTimeStats even = wallTimeStats({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  std::vector<double> many;
  for (int i = 1; i <= 200; ++i) many.push_back(i);
  EXPECT_DOUBLE_EQ(wallTimeStats(many).p99, 198);  // nearest rank: ceil(0.99 * 200) = 198
  const WallTimeStats none = wallTimeStats({});
  EXPECT_TRUE(std::isnan(none.median) && std::isnan(none.p99) && std::isnan(none.mean));
}

TEST(cli_run_report, HealthIsAccumulatedOverSteps) {
  const engine::Scene scene = oneThreadScene();
  RunReport report(scene, 0.002);
  engine::StepReport a;
  a.time = 0.001;
  a.maxElongation = 3e-5;
  a.maxTension = 2;
  a.residual = 1e-9;
  engine::StepReport b;
  b.time = 0.002;
  b.maxElongation = 1e-5;
  b.maxTension = 1;
  b.residual = 1e-12;
  const std::vector<engine::BreakEvent> breaks = {engine::BreakEvent{0.002, 0, 1, 2, 17.5}};
  report.addStep(a, {}, 0.5);
  report.addStep(b, breaks, 1.5);
  EXPECT_EQ(report.steps(), 2);
  EXPECT_DOUBLE_EQ(report.health().maxElongation, 3e-5);
  EXPECT_DOUBLE_EQ(report.health().finalMaxElongation, 1e-5);
  EXPECT_DOUBLE_EQ(report.health().maxTension, 2);
  EXPECT_DOUBLE_EQ(report.health().maxResidual, 1e-9);
  ASSERT_EQ(report.breaks().size(), 1u);
  EXPECT_DOUBLE_EQ(report.breaks()[0].tension, 17.5);
  EXPECT_FALSE(report.failed());
  EXPECT_TRUE(report.failureReason().empty());
  const std::string json = report.json();
  EXPECT_NE(json.find("\"final_max_elongation\": 1.0000000000000001e-05"), std::string::npos) << json;
  EXPECT_NE(
      json.find("{\"time\": 0.002, \"thread\": 0, \"new_thread\": 1, \"segment\": 2, \"tension\": 17.5}"),
      std::string::npos)
      << json;
  EXPECT_NE(json.find("\"segments\": [4]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"failure\": null"), std::string::npos) << json;
}

TEST(cli_run_report, NumericalTroubleFailsTheRun) {
  const engine::Scene scene = oneThreadScene();
  RunReport report(scene, 0.003);
  engine::StepReport ok;
  ok.time = 0.001;
  engine::StepReport bad;
  bad.time = 0.002;
  bad.nanCount = 1;
  bad.diverged = true;
  engine::StepReport failed;
  failed.time = 0.003;
  failed.solverFailed = true;
  report.addStep(ok, {}, 1);
  report.addStep(bad, {}, 1);
  report.addStep(failed, {}, 1);
  EXPECT_TRUE(report.failed());
  EXPECT_EQ(report.health().nanCount, 1);
  EXPECT_EQ(report.health().divergedSteps, 1);
  EXPECT_EQ(report.health().solverFailures, 1);
  const std::string reason = report.failureReason();
  EXPECT_EQ(reason.find('\n'), std::string::npos);
  EXPECT_NE(reason.find("1 NaN events"), std::string::npos) << reason;
  EXPECT_NE(reason.find("t = 0.002 s"), std::string::npos) << reason;
}

}  // namespace
}  // namespace app
