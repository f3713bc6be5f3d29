#pragma once
// What a headless run reports: per-step health and wall time, break events, the final state;
// written as JSON (the `suturesim run --report` contract, DESIGN.md "CLI").

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/scene.h"
#include "engine/solver/step_report.h"
#include "engine/solver/world.h"
#include "exercises/frs_dome_knot/exercise.h"
#include "exercises/metrics.h"

namespace app {

// Wall time per step [ms]; NaN (null in JSON) without steps.
struct WallTimeStats {
  double median = 0;
  double p99 = 0;  ///< nearest-rank 99th percentile
  double mean = 0;
};
WallTimeStats wallTimeStats(std::vector<double> samplesMs);

struct RunHealth {
  engine::Real maxElongation = 0;       ///< max over all steps of the max relative elongation
  engine::Real finalMaxElongation = 0;  ///< the last step's
  engine::Real maxResidual = 0;         ///< max constraint residual [m/s]
  engine::Real maxTension = 0;          ///< [N]
  std::int64_t nanCount = 0;            ///< sum over steps of threads with non-finite values
  std::int64_t divergedSteps = 0;
  std::int64_t solverFailures = 0;  ///< steps in which a factorisation failed
};

class RunReport {
 public:
  RunReport(const engine::Scene& scene, engine::Real duration);
  // An exercise's run: its name, config file, time step and thread segments.
  RunReport(std::string name, std::string file, engine::Real duration, engine::Real timeStep, std::vector<int> segments);

  // After each World::step(), with the step's break events and its wall time.
  void addStep(const engine::StepReport& step, const std::vector<engine::BreakEvent>& breaks, double wallMs);
  // After the last step.
  void setFinalState(const engine::World& world);
  // The run's exercise metrics (tension statistics, time over the warning, instrument paths and
  // collisions), written as "metrics" in the JSON.
  void setMetrics(const exercises::Metrics& metrics) { metrics_ = metrics; }
  // An exercise's state at the end: phase, knot, completion, score; written as "exercise".
  void setExercise(const exercises::ExerciseOutcome& outcome) { exercise_ = outcome; }

  std::int64_t steps() const { return static_cast<std::int64_t>(wallMs_.size()); }
  const RunHealth& health() const { return health_; }
  const std::vector<engine::BreakEvent>& breaks() const { return breaks_; }
  WallTimeStats wallTime() const { return wallTimeStats(wallMs_); }

  // NaN, divergence or a solver failure in some step.
  bool failed() const;
  // One line saying what failed and when first; empty when nothing did.
  std::string failureReason() const;

  std::string json() const;
  // Two lines for a person: steps and speed, health and breaks.
  std::string summary() const;

 private:
  struct ThreadState {
    std::vector<engine::Vec3> nodes;
    std::vector<engine::Real> tension;
  };

  std::string sceneName_;
  std::string sceneFile_;
  engine::Real duration_ = 0;
  engine::Real timeStep_ = 0;
  std::vector<int> segments_;
  std::vector<double> wallMs_;
  RunHealth health_;
  std::optional<exercises::Metrics> metrics_;
  std::optional<exercises::ExerciseOutcome> exercise_;
  engine::Real firstFailureTime_ = 0;
  std::vector<engine::BreakEvent> breaks_;
  engine::Real simTime_ = 0;
  std::vector<ThreadState> final_;
  engine::Energy energy_;
};

// The end of a run or replay: writes the report to `path` when one is given (atomically) and
// says so on out. Returns kExitOk, or kExitRunFailed with the reason on err when the file cannot
// be written or the run failed.
int writeRunReport(const RunReport& report, const std::string& path, std::ostream& out, std::ostream& err);

}  // namespace app
