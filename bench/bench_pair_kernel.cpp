// The SPH right-hand side alone (one evaluation: neighbour passes, pair kernels, volume hold) on
// the N x N lattice of the default scene at Re 100, for the vector engine and the scalar
// reference, and a probe of the core's double-precision FMA throughput to put the pair rate in
// proportion. Run: build/bench/wctgv_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <immintrin.h>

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
  const auto n = static_cast<double>(solver.particles().size());
  state.counters["particles"] = n;
  // The state, the stage copies, the rates, the neighbour list and the scratch.
  state.counters["bytes/particle"] = static_cast<double>(solver.bytes()) / n;
  state.SetLabel(engine == wctgv::sph::Engine::Vector ? solver.instructionSet() : "scalar");
}

void BM_RatesVector(benchmark::State& state) {
  rates(state, wctgv::sph::Engine::Vector);
}
void BM_RatesReference(benchmark::State& state) {
  rates(state, wctgv::sph::Engine::Reference);
}
BENCHMARK(BM_RatesVector)
    ->Arg(64)
    ->Arg(100)
    ->Arg(128)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RatesReference)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();

// Twelve independent chains a = a * b + c, each a vector register: more in flight than the two
// FMA pipes' latency times their throughput, and no memory traffic, so flop/s is the core's peak
// at the widest vectors the kernels use on this CPU (AVX-512, else AVX2).
__attribute__((target("avx512f"), noipa)) double fmaChains512(long iterations, double b, double c) {
  __m512d a[12];
  for (int k = 0; k < 12; ++k) a[k] = _mm512_set1_pd(1.0 + k * 1e-3);
  const __m512d vb = _mm512_set1_pd(b), vc = _mm512_set1_pd(c);
  for (long it = 0; it < iterations; ++it)
    for (auto& x : a) x = _mm512_fmadd_pd(x, vb, vc);
  alignas(64) double lanes[8];
  double s = 0;
  for (const auto& x : a) {
    _mm512_store_pd(lanes, x);
    for (double l : lanes) s += l;
  }
  return s;
}

__attribute__((target("avx2,fma"), noipa)) double fmaChains256(long iterations, double b,
                                                               double c) {
  __m256d a[12];
  for (int k = 0; k < 12; ++k) a[k] = _mm256_set1_pd(1.0 + k * 1e-3);
  const __m256d vb = _mm256_set1_pd(b), vc = _mm256_set1_pd(c);
  for (long it = 0; it < iterations; ++it)
    for (auto& x : a) x = _mm256_fmadd_pd(x, vb, vc);
  alignas(32) double lanes[4];
  double s = 0;
  for (const auto& x : a) {
    _mm256_store_pd(lanes, x);
    s += lanes[0] + lanes[1] + lanes[2] + lanes[3];
  }
  return s;
}

void BM_FmaPeak(benchmark::State& state) {
  const bool avx512 = __builtin_cpu_supports("avx512f");
  if (!avx512 && !(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))) {
    state.SkipWithError("neither AVX-512 nor AVX2 with FMA on this CPU");
    return;
  }
  const long iterations = 1 << 16;
  double b = 0.999999, c = 1e-7;
  benchmark::DoNotOptimize(b);
  benchmark::DoNotOptimize(c);
  for (auto _ : state)
    benchmark::DoNotOptimize(avx512 ? fmaChains512(iterations, b, c)
                                    : fmaChains256(iterations, b, c));
  const double lanes = avx512 ? 8 : 4;
  state.counters["flop/s"] =
      benchmark::Counter(2.0 * lanes * 12.0 * static_cast<double>(iterations) *
                             static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.SetLabel(avx512 ? "avx512" : "avx2");
}
BENCHMARK(BM_FmaPeak)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
