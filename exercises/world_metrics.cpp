#include "exercises/world_metrics.h"

namespace exercises {

void WorldMetrics::fillThreads(const engine::World& world, StepSample& sample) {
  const std::vector<engine::Thread>& threads = world.threads();
  tensions_.resize(threads.size());
  threads_.resize(threads.size());
  for (std::size_t i = 0; i < threads.size(); ++i) {
    std::vector<double>& t = tensions_[i];
    t.clear();
    for (const engine::ThreadSegment& s : threads[i].segments()) t.push_back(s.tension);
    threads_[i] = ThreadTensionSample{t, threads[i].material().ruptureForce};
  }
  sample.threads = threads_;
  sample.breaks = static_cast<int>(world.breakEvents().size());
}

void WorldMetrics::addStep(const engine::World& world, const InstrumentTargets& tips,
                           const std::array<bool, kInstrumentCount>& colliding) {
  StepSample sample;
  fillThreads(world, sample);
  for (std::size_t i = 0; i < tips.size(); ++i) sample.tips[i] = tips[i].position;
  sample.colliding = colliding;
  accumulator_.addStep(sample);
}

void WorldMetrics::addStep(const engine::World& world, const std::array<int, kInstrumentCount>& instruments,
                           const ObstacleSample& obstacles) {
  StepSample sample;
  fillThreads(world, sample);
  for (int i = 0; i < kInstrumentCount; ++i) {
    if (instruments[i] < 0 || !world.hasInstrument(instruments[i])) continue;
    const engine::InstrumentState& s = world.instrument(instruments[i]);
    sample.tips[i] = s.pose.tip;
    sample.contactForce[i] = s.contactForce;
  }
  for (const engine::InstrumentEvent& e : world.instrumentEvents()) {
    for (int i = 0; i < kInstrumentCount; ++i) {
      if (instruments[i] != e.instrument) continue;
      switch (e.kind) {
        case engine::InstrumentEventKind::Grasp: ++sample.grasps[i]; break;
        case engine::InstrumentEventKind::Release: ++sample.releases[i]; break;
        case engine::InstrumentEventKind::Drop: ++sample.drops[i]; break;
        case engine::InstrumentEventKind::Cut: ++sample.cuts[i]; break;
      }
    }
  }
  // Taking and letting go of the needle count as the driver's grasps and releases, as the thread's.
  for (const engine::NeedleEvent& e : world.needleEvents()) {
    if (e.kind == engine::NeedleEventKind::Bent) ++sample.needleBends;
    for (int i = 0; i < kInstrumentCount; ++i) {
      if (instruments[i] != e.instrument) continue;
      if (e.kind == engine::NeedleEventKind::Grasp) ++sample.grasps[i];
      if (e.kind == engine::NeedleEventKind::Release) ++sample.releases[i];
    }
  }
  sample.colliding = obstacles.colliding;
  sample.obstacleForce = obstacles.force;
  sample.obstacleLoadMax = obstacles.loadMax;
  accumulator_.addStep(sample);
}

}  // namespace exercises
