// The SPH right-hand side alone (one evaluation: neighbour passes, pair kernels, volume hold) on
// the N x N lattice of the default scene at Re 100, for the vector engine and the scalar
// reference, and a probe of the core's double-precision FMA throughput to put the pair rate in
// proportion. Run: build/bench/wctgv_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <vector>

#include "sph/pair_kernels.hpp"
#include "sph/solver.hpp"

namespace {

wctgv::Scene scene(int n) {
  wctgv::Scene s;
  s.cells = n;
  s.scales.reynolds = 100;
  s.endTime = 1;
  s.writeInterval = 1;
  return s;
}

void rates(benchmark::State& state, wctgv::sph::Engine engine) {
  wctgv::sph::Solver solver(scene(static_cast<int>(state.range(0))), engine);
  std::vector<double> drho, du, dv;
  solver.derivatives(drho, du, dv);  // builds the neighbour list once
  const auto before = solver.pairInteractions();
  for (auto _ : state) {
    solver.derivatives(drho, du, dv);
    benchmark::DoNotOptimize(drho.data());
  }
  const double pairs = static_cast<double>(solver.pairInteractions() - before);
  state.counters["pairs/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["particles"] = static_cast<double>(solver.particles().size());
  state.SetLabel(engine == wctgv::sph::Engine::Vector ? solver.instructionSet() : "scalar");
}

void BM_RatesVector(benchmark::State& state) {
  rates(state, wctgv::sph::Engine::Vector);
}
void BM_RatesReference(benchmark::State& state) {
  rates(state, wctgv::sph::Engine::Reference);
}
BENCHMARK(BM_RatesVector)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RatesReference)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();

// 16 independent chains of a = a * b + c over 8 doubles each: enough in flight to fill the FMA
// pipes, so flops/s is the core's peak for code the compiler vectorises like the kernels.
__attribute__((target("avx512f,fma"), noinline)) double fmaChains(long iterations, double b,
                                                                  double c) {
  double a[128];
  for (int k = 0; k < 128; ++k) a[k] = 1.0 + k * 1e-3;
  for (long it = 0; it < iterations; ++it) {
#pragma omp simd
    for (int k = 0; k < 128; ++k) a[k] = a[k] * b + c;
    benchmark::ClobberMemory();
  }
  double s = 0;
  for (double x : a) s += x;
  return s;
}

void BM_FmaPeak(benchmark::State& state) {
  if (!__builtin_cpu_supports("avx512f")) {
    state.SkipWithError("no AVX-512 on this CPU");
    return;
  }
  const long iterations = 1 << 16;
  double b = 0.999999, c = 1e-7;
  benchmark::DoNotOptimize(b);
  benchmark::DoNotOptimize(c);
  for (auto _ : state) benchmark::DoNotOptimize(fmaChains(iterations, b, c));
  state.counters["flop/s"] = benchmark::Counter(
      2.0 * 128.0 * static_cast<double>(iterations) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FmaPeak)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
