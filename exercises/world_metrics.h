#pragma once
// Feeds a MetricsAccumulator from the engine's world after each step.

#include <array>
#include <vector>

#include "engine/solver/world.h"
#include "exercises/metrics.h"

namespace exercises {

// The instruments' overlaps with the static obstacles after a step, as the caller measures them
// (frs_dome_knot/instrument_obstacles.h for the exercise).
struct ObstacleSample {
  std::array<bool, kInstrumentCount> colliding{};  ///< some capsule overlaps an obstacle
  std::array<double, kInstrumentCount> force{};    ///< penalty force of its overlaps [N]
  double loadMax = 0;                              ///< largest summed penalty force on one obstacle [N]
};

class WorldMetrics {
 public:
  WorldMetrics(double timeStep, double warningFraction) : accumulator_(timeStep, warningFraction) {}
  WorldMetrics(double timeStep, const CueThresholds& cues)
      : accumulator_(timeStep, cues.tensionWarning, cues.instrumentForceWarning, cues.domeForceWarning) {}

  // After World::step(): the threads' tensions and the step's breaks come from the world; the
  // instruments' tip positions (their targets until the instruments exist) and contacts from the caller.
  void addStep(const engine::World& world, const InstrumentTargets& tips, const std::array<bool, kInstrumentCount>& colliding);
  // The same for a world with engine instruments (ids in Instrument order, -1: none): their real
  // tips, their contact forces on the thread, their grasp, release, drop and cut events and the
  // needles' Bent events.
  void addStep(const engine::World& world, const std::array<int, kInstrumentCount>& instruments,
               const ObstacleSample& obstacles);
  Metrics metrics() const { return accumulator_.metrics(); }

 private:
  void fillThreads(const engine::World& world, StepSample& sample);
  MetricsAccumulator accumulator_;
  std::vector<std::vector<double>> tensions_;  // per thread, reused from step to step
  std::vector<ThreadTensionSample> threads_;
};

}  // namespace exercises
