#pragma once
// The simulated world: threads stepped with a fixed time step. No wall clock and no unordered
// containers, so the same inputs give the same state bit for bit.

#include <cstdint>
#include <vector>

#include "engine/solver/settings.h"
#include "engine/solver/step_report.h"
#include "engine/solver/thread_solver.h"
#include "engine/thread/thread.h"

namespace engine {

struct Energy {
  Real kinetic = 0;    ///< [J]
  Real potential = 0;  ///< gravity, zero at the origin [J]
  Real elastic = 0;    ///< beams and compliant constraints [J]
  Real total() const { return kinetic + potential + elastic; }
};

class World {
 public:
  explicit World(const WorldDef& def) : def_(def) {}

  // Adds a thread; def must pass validateThreadDef. Returns its index.
  int createThread(const ThreadDef& def);

  // Advances by one time step and reports its health. Events of this step are in breakEvents().
  StepReport step();

  const WorldDef& def() const { return def_; }
  Real time() const { return time_; }
  std::int64_t stepCount() const { return steps_; }
  const std::vector<Thread>& threads() const { return threads_; }
  std::vector<Thread>& threads() { return threads_; }
  const std::vector<BreakEvent>& breakEvents() const { return breakEvents_; }
  Energy energy() const;
  // FNV-1a hash of the time and every node's state, for determinism checks.
  std::uint64_t stateHash() const;

 private:
  WorldDef def_;
  std::vector<Thread> threads_;
  std::vector<BreakEvent> breakEvents_;
  ThreadSolver solver_;
  std::vector<ThreadNode> before_;  // state before the thread's step, restored on NaN
  Real time_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace engine
