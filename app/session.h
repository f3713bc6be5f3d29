#pragma once
// What a run or a replay steps: a scene (its thread ends held by the TargetDriver) or an
// exercise (its engine instruments), behind one interface so that run, replay and the headless
// video step and report alike.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "app/input/target_driver.h"
#include "app/render/snapshot.h"
#include "app/run_report.h"
#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "exercises/frs_dome_knot/exercise.h"
#include "exercises/instrument_target.h"
#include "exercises/world_metrics.h"

namespace app {

class Session {
 public:
  virtual ~Session() = default;
  virtual const engine::World& world() const = 0;
  // The targets when nothing drives the instruments: at rest where they start, jaws open.
  virtual exercises::InstrumentTargets restingTargets() const = 0;
  // One step with these targets, metrics included.
  virtual engine::StepReport step(const exercises::InstrumentTargets& targets) = 0;
  // After the last step: the final state, metrics (and the exercise's outcome) into the report.
  virtual void finish(RunReport& report) = 0;
  virtual RunReport makeReport(engine::Real duration) const = 0;
  virtual engine::Real timeStep() const = 0;
  // What a headless video's camera frames; nothing for the whole scene.
  virtual std::optional<Bounds> focus() const { return std::nullopt; }
  // Whether the left and right hands' targets hold the thread now (the window shows it).
  virtual std::array<bool, 2> holding() const = 0;
  // An exercise's state so far (knot, phase, score), for the window's panel; nothing for a scene.
  virtual std::optional<exercises::ExerciseOutcome> exerciseOutcome() const { return std::nullopt; }
};

class SceneSession : public Session {
 public:
  // warningFraction: the tension cue's threshold for the metrics.
  SceneSession(const engine::Scene& scene, double warningFraction);
  const engine::World& world() const override { return world_; }
  exercises::InstrumentTargets restingTargets() const override;
  engine::StepReport step(const exercises::InstrumentTargets& targets) override;
  void finish(RunReport& report) override;
  RunReport makeReport(engine::Real duration) const override { return RunReport(scene_, duration); }
  engine::Real timeStep() const override { return scene_.world.timeStep; }
  std::array<bool, 2> holding() const override { return {driver_.holding(Hand::Left), driver_.holding(Hand::Right)}; }

 private:
  const engine::Scene& scene_;
  engine::World world_;
  TargetDriver driver_;
  exercises::WorldMetrics metrics_;
};

class ExerciseSession : public Session {
 public:
  // `file`: the config as named on the command line, for the report.
  ExerciseSession(std::unique_ptr<exercises::FrsDomeKnotExercise> exercise, std::string file);
  const engine::World& world() const override { return exercise_->world(); }
  exercises::InstrumentTargets restingTargets() const override { return exercise_->restingTargets(); }
  engine::StepReport step(const exercises::InstrumentTargets& targets) override { return exercise_->step(targets); }
  void finish(RunReport& report) override;
  RunReport makeReport(engine::Real duration) const override;
  engine::Real timeStep() const override { return exercise_->config().timeStep; }
  // Around the thread as it starts, 3 cm either side and from 1 cm below to 4 cm above it, where
  // the instruments work (the whole dome is 18 cm wide).
  std::optional<Bounds> focus() const override;
  std::array<bool, 2> holding() const override;
  std::optional<exercises::ExerciseOutcome> exerciseOutcome() const override { return exercise_->outcome(); }
  const exercises::FrsDomeKnotExercise& exercise() const { return *exercise_; }

 private:
  std::unique_ptr<exercises::FrsDomeKnotExercise> exercise_;
  std::string file_;
};

}  // namespace app
