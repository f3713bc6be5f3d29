#include "exercises/world_metrics.h"

namespace exercises {

void WorldMetrics::addStep(const engine::World& world, const InstrumentTargets& tips,
                           const std::array<bool, kInstrumentCount>& colliding) {
  const std::vector<engine::Thread>& threads = world.threads();
  tensions_.resize(threads.size());
  threads_.resize(threads.size());
  for (std::size_t i = 0; i < threads.size(); ++i) {
    std::vector<double>& t = tensions_[i];
    t.clear();
    for (const engine::ThreadSegment& s : threads[i].segments()) t.push_back(s.tension);
    threads_[i] = ThreadTensionSample{t, threads[i].material().ruptureForce};
  }
  StepSample sample;
  sample.threads = threads_;
  for (std::size_t i = 0; i < tips.size(); ++i) sample.tips[i] = tips[i].position;
  sample.colliding = colliding;
  sample.breaks = static_cast<int>(world.breakEvents().size());
  accumulator_.addStep(sample);
}

}  // namespace exercises
