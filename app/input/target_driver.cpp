#include "app/input/target_driver.h"

#include <algorithm>
#include <cassert>

namespace app {
namespace {

InstrumentTarget targetAt(const engine::InstrumentPose& p) {
  InstrumentTarget t;
  t.position = p.tip;
  t.orientation = p.orientation;
  t.jaw = p.jaw;
  return t;
}

engine::InstrumentPose poseOf(const InstrumentTarget& t) { return {t.position, t.orientation, t.jaw}; }

}  // namespace


TargetDriver::TargetDriver(const engine::World& world) {
  if (world.threads().empty() || world.threads()[0].nodeCount() < 2) return;
  hands_[0].binding = {0, 0};
  hands_[1].binding = {0, world.threads()[0].nodeCount() - 1};
}

TargetDriver::TargetDriver(const engine::World& world,
                           const std::array<int, exercises::kInstrumentCount>& instruments)
    : instruments_(instruments) {
  assert(std::all_of(instruments_.begin(), instruments_.end(),
                     [&world](int id) { return id < 0 || world.hasInstrument(id); }));
  (void)world;
}

TargetPair TargetDriver::initialTargets(const engine::World& world) const {
  TargetPair t;
  for (int h = 0; h < 2; ++h) {
    const int id = instrument(instrumentOf(static_cast<Hand>(h)));
    if (id >= 0) {
      t[h] = targetAt(world.instrument(id).pose);
      continue;
    }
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
    const int id = instrument(instrumentOf(static_cast<Hand>(i)));
    if (id >= 0) {
      world.setInstrumentTarget(id, poseOf(targets[i]));
      continue;
    }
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

void TargetDriver::applyScissors(const InstrumentTarget& target, engine::World& world) const {
  const int id = instrument(exercises::Instrument::Scissors);
  if (id >= 0) world.setInstrumentTarget(id, poseOf(target));
}

void TargetDriver::afterStep(const engine::World& world) {
  for (int i = 0; i < 2; ++i) {
    const int id = instrument(instrumentOf(static_cast<Hand>(i)));
    if (id >= 0) hands_[i].holding = world.hasInstrument(id) && world.instrument(id).grasp.active();
  }
  for (const engine::BreakEvent& e : world.breakEvents()) {
    for (HandState& s : hands_) {
      // The thread keeps nodes [0, segment]; the new one holds the rest, renumbered from 0.
      if (s.binding.thread == e.thread && s.binding.node > e.segment)
        s.binding = {e.newThread, s.binding.node - e.segment - 1};
    }
  }
}

exercises::InstrumentTargets restingTargets(const TargetDriver& driver, const engine::World& world) {
  exercises::InstrumentTargets t = instrumentTargets(driver.initialTargets(world));
  const int scissors = driver.instrument(exercises::Instrument::Scissors);
  if (scissors >= 0) t[static_cast<int>(exercises::Instrument::Scissors)] = targetAt(world.instrument(scissors).pose);
  return t;
}

engine::StepReport stepWithTargets(TargetDriver& driver, const exercises::InstrumentTargets& targets,
                                   engine::World& world) {
  TargetPair pair;
  pair[static_cast<int>(Hand::Left)] = targets[static_cast<int>(instrumentOf(Hand::Left))];
  pair[static_cast<int>(Hand::Right)] = targets[static_cast<int>(instrumentOf(Hand::Right))];
  driver.apply(pair, world);
  driver.applyScissors(targets[static_cast<int>(exercises::Instrument::Scissors)], world);
  const engine::StepReport report = world.step();
  driver.afterStep(world);
  return report;
}

}  // namespace app
