// The cost per metre of a ground roll on a window that follows the tire (domain.follow_wheel,
// model.md 2.11) against a fixed strip as long as the roll: the flat roll of
// scenarios/ground-roll-follow-367-80.toml (a 20 m window, 241 x 10 nodes) over `metres` of runway,
// and of scenarios/ground-roll-367-80.toml on a strip of `metres` + 2 m at the same spacing. One
// thread; each iteration is a whole run from touch-down. Reports the wall time per metre of roll
// (ms/m): constant for the window, growing with the length of the fixed strip.
//   build/release/wheelsoil_bench --benchmark_filter=BM_GroundRollPerMetre
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <string>

#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace {

using namespace wheelsoil;

const std::string kScenarios = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/";

void BM_GroundRollPerMetre(benchmark::State& state) {
  omp_set_num_threads(1);
  const bool window = state.range(0) == 1;
  const long metres = long(state.range(1));
  std::vector<std::string> o{"output.vtk=false", "output.figures=false"};
  if (window) {
    o.push_back("domain.runway_length=" + std::to_string(metres));
  } else {  // the strip's 8.33 cm spacing (12 ft over 44 elements), 2 m beyond the roll
    o.push_back("domain.length=" + std::to_string(metres + 2));
    o.push_back("domain.nodes_x=" + std::to_string(long((double(metres + 2) / (12 * 0.3048 / 44)) + 1.5)));
  }
  const std::string file = kScenarios + (window ? "ground-roll-follow-367-80.toml" : "ground-roll-367-80.toml");
  double seconds = 0.0, travel = 0.0;
  for (auto _ : state) {
    Simulation sim(load_scenario(file, o));
    const double x0 = sim.wheel()->x();
    const auto start = std::chrono::steady_clock::now();
    sim.run_until(sim.scenario().solver.end_time);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    travel += sim.wheel()->x() - x0;
  }
  state.counters["ms/m"] = 1e3 * seconds / travel;
  state.counters["roll_m"] = travel / double(state.iterations());
}

}  // namespace

BENCHMARK(BM_GroundRollPerMetre)
    ->ArgsProduct({{1, 0}, {20, 40, 80}})
    ->ArgNames({"window", "metres"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
