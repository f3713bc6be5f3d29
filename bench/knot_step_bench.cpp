// Time per step of the tight knot (issue 3's benchmark): assets/scenes/knot-tighten.yaml pulled
// to 10 N, then timed while held, against the segment count. Not a test: run
// build/bench/bench_knot_step from the project directory.
#include <benchmark/benchmark.h>

#include <string>

#include "engine/scene/scene.h"
#include "engine/solver/world.h"

namespace {

void BM_TightKnotStep(benchmark::State& state) {
  const engine::SceneLoad load =
      engine::loadScene("assets/scenes/knot-tighten.yaml", {"thread.segments=" + std::to_string(state.range(0))});
  if (!load.scene) {
    state.SkipWithError(load.errors.empty() ? "knot-tighten.yaml did not load" : load.errors.front().str().c_str());
    return;
  }
  engine::World world(load.scene->world);
  world.createThread(load.scene->threads[0]);
  while (world.time() < 2.6) world.step();  // the end of the ramp: 10 N on each tail
  int contacts = 0, steps = 0;
  for (auto _ : state) {
    const engine::StepReport r = world.step();
    contacts += r.contacts;
    ++steps;
  }
  state.counters["contacts"] = steps > 0 ? static_cast<double>(contacts) / steps : 0;
}

}  // namespace

BENCHMARK(BM_TightKnotStep)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond)->Iterations(300)->Repetitions(3);
