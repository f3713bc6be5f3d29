// The window's physics loop records what it applied: a session whose targets change at
// wall-clock moments replays bit for bit from its recording. It publishes an exercise's state
// with each snapshot, for the panel.

#include "app/window/simulation_loop.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/input/target_driver.h"
#include "engine/scene/scene.h"
#include "exercises/frs_dome_knot/config.h"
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

// Runs the loop to `stopAt` of simulated time (20 s of wall time at most) and returns the last
// snapshot, with the exercise state published with it.
WorldSnapshot runTo(SimulationLoop& loop, double stopAt, std::optional<exercises::ExerciseOutcome>& exercise) {
  loop.start();
  WorldSnapshot snapshot;
  const auto begin = std::chrono::steady_clock::now();
  while (snapshot.time < stopAt - 1e-9 && std::chrono::steady_clock::now() - begin < std::chrono::seconds(20)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    loop.latest(snapshot, &exercise);
  }
  loop.stop();
  return snapshot;
}

constexpr const char* kKnotFile = "assets/exercises/frs-dome-knot.yaml";

// The shipped FRS dome knot config, read once; null (and the test failed) when it does not load.
const exercises::FrsDomeKnotConfig* knotConfig() {
  static const exercises::FrsDomeKnotLoad load = exercises::loadFrsDomeKnotConfig(kKnotFile);
  if (!load.config) ADD_FAILURE() << kKnotFile << " does not load";
  return load.config ? &*load.config : nullptr;
}

// A loop over a fresh exercise of that config (rebuilt on reset) that pauses at stopAt.
std::unique_ptr<SimulationLoop> knotLoop(const exercises::FrsDomeKnotConfig& config, double stopAt) {
  auto factory = [&config] {
    std::string error;
    std::unique_ptr<exercises::FrsDomeKnotExercise> ex = exercises::FrsDomeKnotExercise::create(config, error);
    EXPECT_TRUE(ex) << error;
    return std::make_unique<ExerciseSession>(std::move(ex), kKnotFile);
  };
  return std::make_unique<SimulationLoop>(factory, stopAt, stopAt);
}

// The exercise's state reaches the panel with the snapshot it belongs to: at 0.2 s the suture
// lies through both eyelets as it starts (the first reading, at 0.05 s, says so), no throw, no
// score yet. A scene publishes none.
TEST(simulation_loop, PublishesTheExerciseStateWithTheSnapshot) {
  const exercises::FrsDomeKnotConfig* config = knotConfig();
  ASSERT_TRUE(config);
  const double stopAt = 0.2;
  const std::unique_ptr<SimulationLoop> loop = knotLoop(*config, stopAt);
  std::optional<exercises::ExerciseOutcome> exercise;
  const WorldSnapshot snapshot = runTo(*loop, stopAt, exercise);
  EXPECT_NEAR(snapshot.time, stopAt, 1e-9);
  ASSERT_TRUE(exercise);
  EXPECT_EQ(exercise->phase, exercises::KnotPhase::Threaded);
  EXPECT_TRUE(exercise->threaded);
  EXPECT_TRUE(exercise->throws.empty());
  ASSERT_FALSE(exercise->events.empty());
  EXPECT_EQ(exercise->events.front().kind, exercises::KnotEventKind::Threaded);
  EXPECT_NEAR(exercise->events.front().time, 0.05, 1e-9);
  EXPECT_FALSE(exercise->score.complete);

  const engine::SceneLoad scene = engine::loadScene("assets/scenes/pendulum.yaml", {"thread.segments=10"});
  ASSERT_TRUE(scene.scene);
  SimulationLoop sceneLoop(*scene.scene, 0.1);
  std::optional<exercises::ExerciseOutcome> none = exercises::ExerciseOutcome{};
  runTo(sceneLoop, 0.1, none);
  EXPECT_FALSE(none);
}

// Swapped onto the scissors, the right hand drives them from where they stand; its needle driver
// keeps its last target, and so every recorded step says.
TEST(simulation_loop, TheRightHandSwapsToTheScissors) {
  const exercises::FrsDomeKnotConfig* config = knotConfig();
  ASSERT_TRUE(config);
  const double stopAt = 0.1;
  const std::unique_ptr<SimulationLoop> knot = knotLoop(*config, stopAt);
  SimulationLoop& loop = *knot;
  const fs::path rec = fs::temp_directory_path() / ("suturesim-swap-" + std::to_string(::getpid()) + ".rec");
  exercises::RecordingHeader header;
  header.timeStep = config->timeStep;
  header.exercise = kKnotFile;
  ASSERT_EQ(loop.record(rec.string(), header), "");

  using exercises::Instrument;
  const InstrumentTarget driverRest = loop.appliedTarget(Instrument::RightDriver);
  InstrumentTarget scissors = loop.appliedTarget(Instrument::Scissors);
  scissors.position.z() += 0.005;
  scissors.jaw = 0.3;
  TargetPair targets = loop.initialTargets();
  target(targets, Hand::Right) = scissors;
  loop.setTargets(targets, Instrument::Scissors);
  std::optional<exercises::ExerciseOutcome> exercise;
  runTo(loop, stopAt, exercise);
  ASSERT_EQ(loop.finishRecording(), "");
  EXPECT_EQ(loop.appliedTarget(Instrument::Scissors).position, scissors.position);
  EXPECT_EQ(loop.appliedTarget(Instrument::RightDriver).position, driverRest.position);

  const exercises::RecordingRead read = exercises::readRecordingFile(rec.string());
  fs::remove(rec);
  ASSERT_TRUE(read.error.empty()) << read.error;
  ASSERT_EQ(read.recording->steps.size(), 100u);
  for (const exercises::InstrumentTargets& step : read.recording->steps) {
    EXPECT_EQ(step[static_cast<int>(Instrument::Scissors)].position, scissors.position);
    EXPECT_EQ(step[static_cast<int>(Instrument::Scissors)].jaw, 0.3);
    EXPECT_EQ(step[static_cast<int>(Instrument::RightDriver)].position, driverRest.position);
    EXPECT_EQ(step[static_cast<int>(Instrument::LeftDriver)].position, targets[0].position);
  }
}

}  // namespace
}  // namespace app
