#pragma once
// The physics in a thread of its own: fixed time step, paced to the wall clock times a speed
// factor, never waiting for the renderer. After steps it publishes a WorldSnapshot into a
// mutex-protected double buffer; the renderer takes the latest one whenever it draws.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "app/input/target_driver.h"
#include "app/input/targets.h"
#include "app/render/snapshot.h"
#include "app/run_report.h"
#include "app/session.h"
#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "exercises/recording.h"

namespace app {

struct LoopStats {
  double stepsPerSecond = 0;  ///< over the last second of wall time
  double realTimeFactor = 0;  ///< simulated seconds per wall second, last second
  double stepMsMean = 0;      ///< mean wall time of a step, last second [ms]
};

class SimulationLoop {
 public:
  // Builds the session to step (again on every reset).
  using SessionFactory = std::function<std::unique_ptr<Session>()>;

  // stopAt: pause when the simulated time reaches it (the --duration of a window session).
  SimulationLoop(const engine::Scene& scene, std::optional<double> stopAt);
  // Any session, an exercise's for instance; reportDuration: the report's nominal duration [s].
  SimulationLoop(SessionFactory makeSession, double reportDuration, std::optional<double> stopAt);
  ~SimulationLoop();
  SimulationLoop(const SimulationLoop&) = delete;
  SimulationLoop& operator=(const SimulationLoop&) = delete;

  void start();
  void stop();

  void setPaused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }
  void requestStep() { stepRequests_.fetch_add(1); }
  void requestReset() { resetRequested_ = true; }
  void setSpeed(double speed) { speed_ = speed; }
  double speed() const { return speed_; }

  // The input side: the targets the physics applies from its next step on, and the instrument
  // the right hand drives (the right needle driver, or the scissors in its place, as a console
  // swaps an arm). An instrument no hand drives keeps its last target.
  void setTargets(const TargetPair& targets, exercises::Instrument rightHand = exercises::Instrument::RightDriver);
  // The target last applied to an instrument: where a hand picks it up when swapped to it.
  InstrumentTarget appliedTarget(exercises::Instrument i) const;
  TargetPair initialTargets() const { return initialTargets_; }
  std::array<bool, 2> holding() const;

  // Records the session into `path` from the first step on (call before start()); the header's
  // initial state hash is filled in. A reset starts the recording over, as it does the report.
  // Returns why the file cannot be written, or empty.
  std::string record(const std::string& path, const exercises::RecordingHeader& header);
  // Ends the recording (call after stop()); returns why writing failed, or empty.
  std::string finishRecording();
  std::int64_t recordedSteps() const { return recorder_ ? recorder_->stepCount() : 0; }

  // Copies the latest snapshot into `out` (and, if asked, the exercise's state at that moment
  // into `exercise`) if a newer one was published since `out` was taken; returns whether it did.
  bool latest(WorldSnapshot& out, std::optional<exercises::ExerciseOutcome>* exercise = nullptr);
  LoopStats stats() const;
  // The run report of the session since the last reset (call after stop(), which completes it
  // with the final state, metrics and, for an exercise, its outcome).
  const RunReport& report() const { return *report_; }
  bool failed() const { return failed_; }

 private:
  void run();
  void rebuild();
  void stepOnce();
  void publish();
  void startRecorder();

  const engine::World& world() const { return session_->world(); }

  engine::Scene scene_;
  SessionFactory makeSession_;
  double reportDuration_ = 0;
  std::optional<double> stopAt_;
  std::unique_ptr<Session> session_;
  std::unique_ptr<RunReport> report_;
  bool reportDone_ = false;
  TargetPair initialTargets_;
  std::string recordPath_;
  exercises::RecordingHeader recordHeader_;
  std::unique_ptr<exercises::RecordingWriter> recorder_;
  std::string recordError_;  ///< the first write failure in the physics thread

  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> paused_{false};
  std::atomic<bool> resetRequested_{false};
  std::atomic<int> stepRequests_{0};
  std::atomic<double> speed_{1.0};
  std::atomic<bool> failed_{false};

  mutable std::mutex targetMutex_;
  TargetPair targets_;
  exercises::Instrument rightHand_ = exercises::Instrument::RightDriver;
  exercises::InstrumentTargets applied_{};  ///< every instrument's target in the last step
  std::array<bool, 2> holding_{false, false};

  // Double buffer: the physics fills back_ without a lock and swaps it in under the lock.
  mutable std::mutex snapshotMutex_;
  WorldSnapshot front_, back_;
  std::optional<exercises::ExerciseOutcome> frontExercise_, backExercise_;  ///< with the snapshot
  std::uint64_t frontVersion_ = 0;
  std::uint64_t takenVersion_ = 0;

  mutable std::mutex statsMutex_;
  LoopStats stats_;
  double lastStepMs_ = 0;
};

}  // namespace app
