// The cost of the ALE soil (model.md 2.10) against the Lagrangian one: the reference landing (the
// built-in scenario: soil A, the 46 x 16 tire at 95 mph) at domain.refine = 4 (176 x 36 elements),
// stepped from the same state (0.02 s, the tire in contact) with a remap every `every` steps (both
// triggers off; every = 0: the Lagrangian step of the same run). Reports steps per second and the
// elements a remap moved; the remap's amortised cost is the difference of the step times.
//   build/release/wheelsoil_bench --benchmark_filter=BM_Ale
#include <benchmark/benchmark.h>
#include <omp.h>

#include <optional>
#include <string>

#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace {

using namespace wheelsoil;

void BM_AleLanding(benchmark::State& state) {
  omp_set_num_threads(1);
  const int every = int(state.range(0));
  Simulation sim(load_scenario(std::nullopt, {"domain.refine=4", "output.vtk=false", "solver.mesh_motion=\"ale\"",
                                              "solver.ale.every=" + std::to_string(every), "solver.ale.trigger_move=0",
                                              "solver.ale.trigger_angle=0"}));
  sim.run_until(0.02);
  const std::uint64_t remaps = sim.ale_record()->remaps;
  for (auto _ : state) sim.step();
  state.counters["elements"] = double(sim.soil().element_count());
  state.counters["remaps/step"] = double(sim.ale_record()->remaps - remaps) / double(state.iterations());
  state.counters["steps/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_AleLanding)->Arg(0)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond)->Iterations(200);
