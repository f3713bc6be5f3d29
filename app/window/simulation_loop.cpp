#include "app/window/simulation_loop.h"

#include <algorithm>
#include <chrono>

#include "app/render/color_cues.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

// Behind the wall clock by more than this, the simulation slows down instead of catching up.
constexpr double kMaxLag = 0.05;  // [s of simulated time]
// Publish at least this often while stepping [s of wall time].
constexpr double kPublishInterval = 1.0 / 240;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

SimulationLoop::SimulationLoop(const engine::Scene& scene, std::optional<double> stopAt)
    : scene_(scene), reportDuration_(stopAt.value_or(scene.duration)), stopAt_(stopAt) {
  // The scene's thread ends held by the TargetDriver, with the default tension cue for metrics.
  makeSession_ = [this] { return std::make_unique<SceneSession>(scene_, ColorCues{}.tension.warningFraction); };
  rebuild();
}

SimulationLoop::SimulationLoop(SessionFactory makeSession, double reportDuration, std::optional<double> stopAt)
    : makeSession_(std::move(makeSession)), reportDuration_(stopAt.value_or(reportDuration)), stopAt_(stopAt) {
  rebuild();
}

SimulationLoop::~SimulationLoop() { stop(); }

void SimulationLoop::rebuild() {
  session_ = makeSession_();
  report_ = std::make_unique<RunReport>(session_->makeReport(reportDuration_));
  reportDone_ = false;
  const exercises::InstrumentTargets rest = session_->restingTargets();
  for (const Hand h : {Hand::Left, Hand::Right})
    initialTargets_[static_cast<int>(h)] = rest[static_cast<int>(instrumentOf(h))];
  {
    std::lock_guard lock(targetMutex_);
    targets_ = initialTargets_;
    rightHand_ = exercises::Instrument::RightDriver;
    applied_ = rest;
  }
  if (recorder_) {
    // The session starts over, and so does its recording.
    recorder_.reset();
    recordError_.clear();
    startRecorder();
  }
  publish();
}

void SimulationLoop::startRecorder() {
  recordHeader_.initialStateHash = world().stateHash();
  recorder_ = std::make_unique<exercises::RecordingWriter>(recordPath_, recordHeader_);
  if (!recorder_->error().empty()) recordError_ = recorder_->error();
}

std::string SimulationLoop::record(const std::string& path, const exercises::RecordingHeader& header) {
  recordPath_ = path;
  recordHeader_ = header;
  startRecorder();
  return recordError_;
}

std::string SimulationLoop::finishRecording() {
  if (!recorder_) return {};
  if (recordError_.empty() && !recorder_->finish(world().stateHash())) recordError_ = recorder_->error();
  return recordError_;
}

void SimulationLoop::start() {
  if (running_) return;
  running_ = true;
  thread_ = std::thread([this] { run(); });
}

void SimulationLoop::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  if (!reportDone_) {
    session_->finish(*report_);
    reportDone_ = true;
  }
}

void SimulationLoop::setTargets(const TargetPair& targets, exercises::Instrument rightHand) {
  std::lock_guard lock(targetMutex_);
  targets_ = targets;
  rightHand_ = rightHand;
}

InstrumentTarget SimulationLoop::appliedTarget(exercises::Instrument i) const {
  std::lock_guard lock(targetMutex_);
  return applied_[static_cast<int>(i)];
}

std::array<bool, 2> SimulationLoop::holding() const {
  std::lock_guard lock(targetMutex_);
  return holding_;
}

bool SimulationLoop::latest(WorldSnapshot& out, std::optional<exercises::ExerciseOutcome>* exercise) {
  std::lock_guard lock(snapshotMutex_);
  if (frontVersion_ == takenVersion_) return false;
  out = front_;
  if (exercise) *exercise = frontExercise_;
  takenVersion_ = frontVersion_;
  return true;
}

LoopStats SimulationLoop::stats() const {
  std::lock_guard lock(statsMutex_);
  return stats_;
}

void SimulationLoop::stepOnce() {
  exercises::InstrumentTargets all;
  {
    std::lock_guard lock(targetMutex_);
    all = applied_;
    all[static_cast<int>(instrumentOf(Hand::Left))] = targets_[static_cast<int>(Hand::Left)];
    all[static_cast<int>(rightHand_)] = targets_[static_cast<int>(Hand::Right)];
    applied_ = all;
  }
  const auto start = Clock::now();
  const engine::StepReport step = session_->step(all);
  lastStepMs_ = 1e3 * seconds(Clock::now() - start);
  report_->addStep(step, world().breakEvents(), lastStepMs_);
  if (recorder_ && recordError_.empty() && !recorder_->addStep(all, [this] { return world().stateHash(); }))
    recordError_ = recorder_->error();
  {
    std::lock_guard lock(targetMutex_);
    holding_ = session_->holding();
  }
  back_.lastStep = step;
  if (step.diverged || step.nanCount > 0 || step.solverFailed) {
    // Numerical trouble: the engine kept the last good state; stop and let the user decide.
    failed_ = true;
    paused_ = true;
  }
}

void SimulationLoop::publish() {
  const engine::StepReport last = back_.lastStep;
  const int breaks = static_cast<int>(report_->breaks().size());
  back_ = takeSnapshot(world());
  back_.lastStep = last;
  back_.stepMs = lastStepMs_;
  back_.breaks = breaks;
  backExercise_ = session_->exerciseOutcome();
  std::lock_guard lock(snapshotMutex_);
  std::swap(front_, back_);
  std::swap(frontExercise_, backExercise_);
  ++frontVersion_;
}

void SimulationLoop::run() {
  const double h = world().def().timeStep;
  auto last = Clock::now(), lastPublish = last, windowStart = last;
  double owed = 0;  // simulated time the wall clock asks for [s]
  std::int64_t windowSteps = 0;
  double windowStepMs = 0, windowSim = 0;
  while (running_) {
    if (resetRequested_.exchange(false)) {
      rebuild();
      failed_ = false;
      owed = 0;
    }
    const auto now = Clock::now();
    const double wall = seconds(now - last);
    last = now;
    const bool atEnd = stopAt_ && world().time() >= *stopAt_ - 0.5 * h;
    int steps = 0;
    if (!paused_ && !atEnd) {
      owed = std::min(owed + wall * speed_, kMaxLag);
      // Step while owed, but hand the snapshot over at least every kPublishInterval.
      const auto batchStart = Clock::now();
      while (owed >= h && running_ && !paused_ && seconds(Clock::now() - batchStart) < kPublishInterval) {
        stepOnce();
        owed -= h;
        ++steps;
        windowStepMs += lastStepMs_;
        if (stopAt_ && world().time() >= *stopAt_ - 0.5 * h) break;
      }
    } else {
      owed = 0;
      for (int n = stepRequests_.exchange(0); n > 0 && !failed_; --n, ++steps) {
        stepOnce();
        windowStepMs += lastStepMs_;
      }
    }
    windowSteps += steps;
    windowSim += steps * h;
    if (steps > 0 || seconds(now - lastPublish) > 0.1) {
      publish();
      lastPublish = now;
    }
    if (const double span = seconds(now - windowStart); span >= 1.0) {
      std::lock_guard lock(statsMutex_);
      stats_.stepsPerSecond = static_cast<double>(windowSteps) / span;
      stats_.realTimeFactor = windowSim / span;
      stats_.stepMsMean = windowSteps > 0 ? windowStepMs / static_cast<double>(windowSteps) : 0;
      windowStart = now;
      windowSteps = 0;
      windowStepMs = windowSim = 0;
    }
    // Sleep until the next step is owed (or briefly while paused).
    const double wait = paused_ || atEnd ? 2e-3 : std::max(0.0, (h - owed) / std::max(speed_.load(), 1e-3));
    if (wait > 2e-4) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(wait, 5e-3)));
  }
  publish();
}

}  // namespace app
