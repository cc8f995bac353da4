// The spectral reference's cost: one RK4 step at N modes, and the goal run of docs/reference.md,
// 64^2 modes, Mach 0.1, Re 100 from t = 0 to 1 (goal: <= 5 s on one core).
//   build/bench/wctgv_bench --benchmark_filter=Reference
#include <benchmark/benchmark.h>

#include "reference/spectral.hpp"

namespace {

wctgv::analytic::Parameters goal() {
  return {0.01, 0.01, wctgv::analytic::ViscousForm::D,
          wctgv::analytic::InitialState::WeaklyCompressible};
}

void BM_ReferenceStep(benchmark::State& state) {
  wctgv::reference::Options o;
  o.modes = static_cast<int>(state.range(0));
  wctgv::reference::Solver solver(goal(), o);
  for (auto _ : state) solver.advance(solver.time() + solver.maxTimeStep());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceStep)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond);

void BM_ReferenceGoalRun(benchmark::State& state) {
  for (auto _ : state) {
    const auto run = wctgv::reference::solve(goal(), {1.0}, {}, false);
    benchmark::DoNotOptimize(run.snapshots.back().q.data());
  }
}
BENCHMARK(BM_ReferenceGoalRun)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
