#pragma once
// The simulated world: threads and rigid shapes stepped with a fixed time step. No wall clock and
// no unordered containers, so the same inputs give the same state bit for bit.

#include <cstdint>
#include <map>
#include <vector>

#include "engine/collision/contact.h"
#include "engine/collision/shape.h"
#include "engine/solver/constraint_problem.h"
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
  // Adds a static rigid shape. Returns its index.
  int addShape(const Shape& shape);

  // Advances by one time step and reports its health. Events of this step are in breakEvents().
  StepReport step();

  const WorldDef& def() const { return def_; }
  Real time() const { return time_; }
  std::int64_t stepCount() const { return steps_; }
  const std::vector<Thread>& threads() const { return threads_; }
  std::vector<Thread>& threads() { return threads_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  // Contacts of the last step with their solved impulses (force = impulse / h).
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<BreakEvent>& breakEvents() const { return breakEvents_; }
  Energy energy() const;
  // FNV-1a hash of the time and every node's state, for determinism checks.
  std::uint64_t stateHash() const;

 private:
  // The dynamic state a step changes (when no thread breaks), to redo a step.
  struct Snapshot {
    std::vector<std::vector<ThreadNode>> nodes;
    std::vector<std::vector<Real>> tensions;
    std::map<std::uint64_t, Vec3> warmStart;
    Real time = 0;
    std::size_t events = 0;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);
  StepReport advance(Real h, int depth);
  // One step of length def.timeStep; a thread whose step is not finite gets its nodes back from
  // `before`.
  StepReport stepOnce(const WorldDef& def, const Snapshot& before);
  static StepReport merge(const StepReport& a, const StepReport& b);
  void buildRows(Real h);
  std::pair<Vec3, Vec3> contactTangents(const Contact& c) const;
  void solveContacts(const WorldDef& def, StepReport& report);
  void breakThreads(StepReport& report);
  // The contacts' gaps at the end of the step, along their normals: adds them to the report's
  // penetrations and flags the step when one went deeper than allowed.
  void checkEndGaps(const WorldDef& def, StepReport& report) const;

  WorldDef def_;
  std::vector<Thread> threads_;
  std::vector<Shape> shapes_;
  std::vector<BreakEvent> breakEvents_;
  std::vector<ThreadSolver> solvers_;
  std::vector<char> prepared_;
  ContactDetector detector_;
  std::vector<Contact> contacts_;
  std::vector<std::vector<Vec3>> motion_;  // per thread and node: the step's predicted velocity
  std::map<std::uint64_t, Vec3> warmStart_;  // contact key -> last world-frame impulse

  // Constraint rows for the Gauss-Seidel solve: entries, kinds and targets.
  struct Row {
    RowEntry entries[4];
    int count = 0;
  };
  std::vector<Row> rows_;
  ConstraintProblem problem_;
  VecX lambda_;
  std::vector<std::vector<Vec6>> dv_;
  std::vector<std::vector<Real>> dmu_, lengthImpulse_;

  Real time_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace engine
