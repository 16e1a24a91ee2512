// What the machine itself can do, measured beside the soil step so that the step can be placed
// against its rooflines (docs/performance.md):
//   BM_MemoryTriad    a = b + s c over three arrays (STREAM's triad); counter "bytes/s" counts
//                     the 24 bytes each element reads and writes (write-allocate not counted);
//                     sizes from a cache-resident 3 x 128 KiB to 3 x 32 MiB, past the L3 cache;
//   BM_ArithmeticPeak independent chains of vector multiply and add (AVX2, 4 doubles, no FMA:
//                     the operations the kernels use); counter "flop/s".
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace {

void BM_MemoryTriad(benchmark::State& state) {
  const std::size_t n = std::size_t(state.range(0)) * 1024 / sizeof(double);
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 1.5 * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["bytes/s"] = benchmark::Counter(24.0 * double(n) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate);
}

__attribute__((target("avx2"))) void BM_ArithmeticPeak(benchmark::State& state) {
  typedef double v4 __attribute__((vector_size(32)));
  constexpr int kChains = 12;  // enough to cover the 3-cycle latencies of both pipes
  v4 x[kChains];
  for (int k = 0; k < kChains; ++k) x[k] = v4{1.0, 1.0, 1.0, 1.0} + double(k) * 1e-9;
  const v4 m = {0.999999999, 0.999999999, 0.999999999, 0.999999999}, s = {1e-9, 1e-9, 1e-9, 1e-9};
  constexpr long kRounds = 1 << 16;
  for (auto _ : state) {
    for (long r = 0; r < kRounds; ++r)
      for (int k = 0; k < kChains; ++k) x[k] = x[k] * m + s;
    benchmark::DoNotOptimize(x);
  }
  state.counters["flop/s"] = benchmark::Counter(
      8.0 * kChains * kRounds * double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

// Kibibytes per array.
BENCHMARK(BM_MemoryTriad)
    ->Arg(128)
    ->Arg(1024)
    ->Arg(8192)
    ->Arg(32768)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArithmeticPeak)->Unit(benchmark::kMicrosecond);
