// The window's physics loop records what it applied: a session whose targets change at
// wall-clock moments replays bit for bit from its recording.

#include "app/window/simulation_loop.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/input/target_driver.h"
#include "engine/scene/scene.h"
#include "exercises/recording.h"

namespace app {
namespace {

namespace fs = std::filesystem;

TEST(simulation_loop, RecordsTheTargetsItApplied) {
  const engine::SceneLoad load = engine::loadScene("assets/scenes/pendulum.yaml", {"thread.segments=10"});
  ASSERT_TRUE(load.scene);
  const fs::path file = fs::temp_directory_path() / ("suturesim-loop-" + std::to_string(::getpid()) + ".rec");
  const double stopAt = 1.5;
  SimulationLoop loop(*load.scene, stopAt);
  exercises::RecordingHeader header;
  header.timeStep = load.scene->world.timeStep;
  header.exercise = "assets/scenes/pendulum.yaml";
  ASSERT_EQ(loop.record(file.string(), header), "");
  loop.setSpeed(5);
  loop.start();
  // Grab the free end and lift it while the physics runs, at whatever step the clock gives.
  TargetPair targets = loop.initialTargets();
  WorldSnapshot snapshot;
  const auto begin = std::chrono::steady_clock::now();
  while (snapshot.time < stopAt - 1e-9 && std::chrono::steady_clock::now() - begin < std::chrono::seconds(20)) {
    target(targets, Hand::Right).jaw = 0;
    target(targets, Hand::Right).position.z() += 2e-4;
    loop.setTargets(targets);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    loop.latest(snapshot);
  }
  loop.stop();
  ASSERT_EQ(loop.finishRecording(), "");

  const exercises::RecordingRead read = exercises::readRecordingFile(file.string());
  fs::remove(file);
  ASSERT_TRUE(read.error.empty()) << read.error;
  const exercises::Recording& rec = *read.recording;
  ASSERT_EQ(static_cast<std::int64_t>(rec.steps.size()), loop.recordedSteps());
  ASSERT_EQ(rec.steps.size(), 1500u);
  EXPECT_TRUE(rec.steps.back()[static_cast<int>(exercises::Instrument::RightDriver)].grasping());

  engine::World world(load.scene->world);
  for (const engine::ThreadDef& t : load.scene->threads) world.createThread(t);
  EXPECT_EQ(world.stateHash(), rec.header.initialStateHash);
  TargetDriver driver(world);
  std::size_t mark = 0;
  for (std::size_t i = 0; i < rec.steps.size(); ++i) {
    stepWithTargets(driver, rec.steps[i], world);
    if (mark < rec.hashes.size() && rec.hashes[mark].steps == static_cast<std::int64_t>(i + 1)) {
      EXPECT_EQ(world.stateHash(), rec.hashes[mark].hash) << "after step " << i + 1;
      ++mark;
    }
  }
  EXPECT_EQ(mark, rec.hashes.size());
  // The end really moved: not the hash of the untouched pendulum.
  engine::World still(load.scene->world);
  for (const engine::ThreadDef& t : load.scene->threads) still.createThread(t);
  for (int i = 0; i < 1500; ++i) still.step();
  EXPECT_NE(still.stateHash(), rec.hashes.back().hash);
}

}  // namespace
}  // namespace app
