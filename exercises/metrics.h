#pragma once
// An exercise's running metrics, fed once per step with what the step did, and the score they
// give under a config's weights. Pure: no world, no clock; the caller extracts each step's sample.

#include <array>
#include <cstdint>
#include <span>

#include "engine/math/types.h"
#include "exercises/instrument_target.h"
#include "exercises/scoring.h"

namespace exercises {

// One thread's segment tensions after a step.
struct ThreadTensionSample {
  std::span<const double> tensions;  ///< per segment [N]
  double ruptureForce = 0;           ///< of the thread's material [N]
};

// What one step did.
struct StepSample {
  std::span<const ThreadTensionSample> threads;
  std::array<engine::Vec3, kInstrumentCount> tips{};  ///< instrument tip positions after the step [m]
  std::array<bool, kInstrumentCount> colliding{};     ///< instrument overlapping the dome or an eyelet
  // Penalty force of the dome and eyelets on each instrument (engine/rigid/instrument_collision.h) [N].
  std::array<double, kInstrumentCount> obstacleForce{};
  double obstacleLoadMax = 0;  ///< largest penalty force of the instruments on one obstacle [N]
  int needleBends = 0;         ///< needle Bent events in this step
  int breaks = 0;                                     ///< thread ruptures in this step
  std::array<double, kInstrumentCount> contactForce{};  ///< instrument's contact force on the thread this step [N]
  // Instrument events of this step (engine InstrumentEventKind), per instrument.
  std::array<int, kInstrumentCount> grasps{}, releases{}, drops{}, cuts{};
};

struct Metrics {
  std::int64_t steps = 0;
  double time = 0;                  ///< simulated [s]
  // Statistics of the thread's peak tension (the largest segment tension of each step) over steps.
  double tensionMax = 0;            ///< [N]
  double tensionMean = 0;           ///< [N]
  double tensionStd = 0;            ///< population standard deviation [N]
  double timeOverWarning = 0;       ///< time with some thread at or above its warning tension [s]
  int breakages = 0;
  std::array<double, kInstrumentCount> pathLength{};  ///< tip path per instrument [m]
  std::array<int, kInstrumentCount> collisions{};     ///< contacts begun, per instrument
  std::array<double, kInstrumentCount> collisionTime{};  ///< time in contact, per instrument [s]
  std::array<double, kInstrumentCount> contactForceMax{};  ///< largest contact force on the thread [N]
  std::array<double, kInstrumentCount> contactForceMean{};  ///< mean over steps [N]
  std::array<int, kInstrumentCount> grasps{}, releases{}, drops{}, cuts{};
  // Time with the instrument's force (thread contacts plus obstacle penalty, what its jaw cue
  // shows) at or above the instrument force warning [s].
  std::array<double, kInstrumentCount> timeOverForceWarning{};
  double timeOverDomeWarning = 0;  ///< time with some obstacle's load at or above the dome force warning [s]
  int needleBends = 0;             ///< times a needle passed its elastic limit (Bent events)

  double totalPathLength() const;
  int totalCollisions() const;
  double totalCollisionTime() const;
};

// The penalties of each kind [points] and the score.
struct Score {
  double time = 0, overWarning = 0, breakage = 0, collisions = 0, collisionTime = 0, pathLength = 0;
  double penalties() const { return time + overWarning + breakage + collisions + collisionTime + pathLength; }
  double total = 0;  ///< max(0, maxScore - penalties())
};

class MetricsAccumulator {
 public:
  // timeStep: the fixed step [s]; warningFraction: the tension cue's threshold as a fraction of
  // each thread's rupture force (a config's cues.tension_warning) [-]; the force warnings [N] are
  // cues.instrument_force_warning and cues.dome_force_warning.
  MetricsAccumulator(double timeStep, double warningFraction,
                     double instrumentForceWarning = CueThresholds{}.instrumentForceWarning,
                     double domeForceWarning = CueThresholds{}.domeForceWarning);

  void addStep(const StepSample& sample);
  Metrics metrics() const;

 private:
  double h_;
  double warning_;  // fraction of the rupture force
  double instrumentForceWarning_, domeForceWarning_;  // [N]
  Metrics m_;
  double meanTension_ = 0, m2Tension_ = 0;  // Welford's running mean and sum of squared deviations
  std::array<engine::Vec3, kInstrumentCount> lastTips_{};
  std::array<bool, kInstrumentCount> wasColliding_{};
};

Score score(const Metrics& metrics, const ScoringWeights& weights);

}  // namespace exercises
