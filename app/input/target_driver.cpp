#include "app/input/target_driver.h"

namespace app {

TargetDriver::TargetDriver(const engine::World& world) {
  if (world.threads().empty() || world.threads()[0].nodeCount() < 2) return;
  hands_[0].binding = {0, 0};
  hands_[1].binding = {0, world.threads()[0].nodeCount() - 1};
}

TargetPair TargetDriver::initialTargets(const engine::World& world) const {
  TargetPair t;
  for (int h = 0; h < 2; ++h) {
    const NodeBinding& b = hands_[h].binding;
    if (!b.valid()) continue;
    const engine::ThreadNode& n = world.threads()[b.thread].nodes()[b.node];
    t[h].position = n.x;
    t[h].orientation = n.q;
  }
  return t;
}

void TargetDriver::apply(const TargetPair& targets, engine::World& world) {
  const double h = world.def().timeStep;
  for (int i = 0; i < 2; ++i) {
    HandState& s = hands_[i];
    if (!s.binding.valid()) continue;
    engine::ThreadNode& node = world.threads()[s.binding.thread].nodes()[s.binding.node];
    const bool grasp = targets[i].grasping();
    if (grasp && !s.holding) {
      s.ownFixed = node.fixedPosition;
      s.holding = true;
    } else if (!grasp && s.holding) {
      node.fixedPosition = s.ownFixed;
      s.holding = false;
    }
    if (!s.holding) continue;
    node.fixedPosition = true;
    engine::Vec3 move = targets[i].position - node.x;
    const double limit = maxSpeed * h;
    if (move.norm() > limit) move *= limit / move.norm();
    node.x += move;
    node.v.setZero();
  }
}

void TargetDriver::afterStep(const engine::World& world) {
  for (const engine::BreakEvent& e : world.breakEvents()) {
    for (HandState& s : hands_) {
      // The thread keeps nodes [0, segment]; the new one holds the rest, renumbered from 0.
      if (s.binding.thread == e.thread && s.binding.node > e.segment)
        s.binding = {e.newThread, s.binding.node - e.segment - 1};
    }
  }
}

exercises::InstrumentTargets restingTargets(const TargetDriver& driver, const engine::World& world) {
  return instrumentTargets(driver.initialTargets(world));
}

engine::StepReport stepWithTargets(TargetDriver& driver, const exercises::InstrumentTargets& targets,
                                   engine::World& world) {
  TargetPair pair;
  pair[static_cast<int>(Hand::Left)] = targets[static_cast<int>(instrumentOf(Hand::Left))];
  pair[static_cast<int>(Hand::Right)] = targets[static_cast<int>(instrumentOf(Hand::Right))];
  driver.apply(pair, world);
  const engine::StepReport report = world.step();
  driver.afterStep(world);
  return report;
}

}  // namespace app
