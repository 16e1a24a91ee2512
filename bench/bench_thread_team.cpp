// The cost of the soil step's coordination (solver/thread_team.hpp), apart from its work: one
// run() of an empty task on a team of 1 and 2 members (a pass's start and join), and one barrier
// inside a task. Both are a cache line or two sent between the processors and back, so they show
// what the host's processors cost each other (docs/performance.md, "The threads' coordination").
//   build/release/wheelsoil_bench --benchmark_filter=BM_Team
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstddef>

#include "solver/thread_team.hpp"

namespace {

using wheelsoil::ThreadTeam;

// One pass with no work: the members are started and joined.
void BM_TeamPass(benchmark::State& state) {
  ThreadTeam team(std::size_t(state.range(0)));
  std::atomic<std::size_t> calls{0};
  auto task = [&](std::size_t) { calls.fetch_add(1, std::memory_order_relaxed); };
  for (auto _ : state) team.run(task);
  state.counters["members"] = double(team.size());
  benchmark::DoNotOptimize(calls.load());
}

// One pass with 100 barriers and no other work: the time per barrier, the pass's own cost
// shared out.
void BM_TeamBarrier(benchmark::State& state) {
  constexpr int kBarriers = 100;
  ThreadTeam team(std::size_t(state.range(0)));
  auto task = [&](std::size_t) {
    for (int b = 0; b < kBarriers; ++b) team.barrier();
  };
  for (auto _ : state) team.run(task);
  state.SetItemsProcessed(state.iterations() * kBarriers);
  state.counters["members"] = double(team.size());
}

BENCHMARK(BM_TeamPass)->Arg(1)->Arg(2)->Unit(benchmark::kNanosecond)->UseRealTime();
BENCHMARK(BM_TeamBarrier)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
