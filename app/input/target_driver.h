#pragma once
// Instrument targets acting on the world until instruments exist: the left target holds the
// first node of thread 0, the right target its last node, whenever that target's jaw is closed
// (grasping). A held node is pinned and moved towards its target each step, at most maxSpeed,
// through the thread's public node state (the engine has no mutable drive yet); released, it
// gets its own pinning back. Breaks move the binding to the piece that holds the node.

#include <array>

#include "app/input/targets.h"
#include "engine/solver/world.h"

namespace app {

struct NodeBinding {
  int thread = -1;  ///< -1: nothing to hold
  int node = -1;
  bool valid() const { return thread >= 0; }
};

class TargetDriver {
 public:
  double maxSpeed = 0.5;  ///< fastest a held node moves towards its target [m/s]

  explicit TargetDriver(const engine::World& world);

  // Targets at the bound nodes, jaws open.
  TargetPair initialTargets(const engine::World& world) const;
  // Before World::step().
  void apply(const TargetPair& targets, engine::World& world);
  // After World::step(), with its break events.
  void afterStep(const engine::World& world);

  const NodeBinding& binding(Hand h) const { return hands_[static_cast<int>(h)].binding; }
  bool holding(Hand h) const { return hands_[static_cast<int>(h)].holding; }

 private:
  struct HandState {
    NodeBinding binding;
    bool holding = false;
    bool ownFixed = false;  ///< the node's pinning before it was held
  };
  std::array<HandState, 2> hands_;
};

// The needle drivers' targets (in exercises::InstrumentTargets order) at rest on the bound thread
// nodes with open jaws; the scissors rest at the origin, open.
exercises::InstrumentTargets restingTargets(const TargetDriver& driver, const engine::World& world);
// One World::step() with the needle drivers' targets applied through the driver (the scissors
// have nothing to drive yet). Runs and replays share it, so both step alike.
engine::StepReport stepWithTargets(TargetDriver& driver, const exercises::InstrumentTargets& targets,
                                   engine::World& world);

}  // namespace app
