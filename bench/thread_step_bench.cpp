// Time per step of a freely swinging thread (clamped at one end, released horizontally under
// gravity), against the segment count. Not a test: run build/bench/bench_thread_step.
#include <benchmark/benchmark.h>

#include "engine/solver/world.h"

namespace {

engine::ThreadDef swingingThread(int segments) {
  engine::ThreadDef def;
  def.material.name = "vicryl-3-0";
  def.length = 0.12;
  def.segments = segments;
  def.clamps.push_back({0, true, false});
  return def;
}

void BM_FreeThreadStep(benchmark::State& state, engine::ConstraintSolver method, bool contacts) {
  engine::WorldDef wd;
  wd.solver.method = method;
  wd.contact.enabled = contacts;  // self-contact detection runs (and finds nothing) when on
  engine::World world(wd);
  world.createThread(swingingThread(static_cast<int>(state.range(0))));
  for (int i = 0; i < 50; ++i) world.step();  // leave the straight start: a moving, bent thread
  for (auto _ : state) benchmark::DoNotOptimize(world.step());
  state.SetComplexityN(state.range(0));
}

}  // namespace

BENCHMARK_CAPTURE(BM_FreeThreadStep, direct, engine::ConstraintSolver::Direct, true)
    ->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK_CAPTURE(BM_FreeThreadStep, direct_no_contact, engine::ConstraintSolver::Direct, false)
    ->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK_CAPTURE(BM_FreeThreadStep, gauss_seidel, engine::ConstraintSolver::GaussSeidel, true)
    ->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);
