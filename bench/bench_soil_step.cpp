// Speed of one full soil time step (element pass, boundaries, node pass, velocity update,
// hour-glass correction, displacement update) with the source's viscoelastic soil A, Last-Harkness
// hour-glass control and transmitting sides, on meshes of 100x25, 400x100 and 1600x400 elements.
// Reports element updates per second (counter "elem_updates/s") for 1 thread and for all threads.
//   build/release/wheelsoil_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "material/standard_linear_solid.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"

namespace {

using namespace wheelsoil;

void BM_SoilStep(benchmark::State& state) {
  const int nx = int(state.range(0)), ny = int(state.range(1));
  const int threads = state.range(2) == 0 ? omp_get_num_procs() : int(state.range(2));
  omp_set_num_threads(threads);
  StructuredMesh mesh = make_rectangular_mesh(3.658 * nx / 44.0, 1.219 * ny / 9.0, nx + 1, ny + 1, 0.0, 0.3 * 9.0 / ny);
  SoilModel soil(std::move(mesh), std::make_unique<StandardLinearSolid>(StandardLinearSolidParameters{}),
                 SoilSettings{}, BoundaryConditions{});
  // A smooth initial velocity field so that every element strains.
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    soil.nodes().vy[n] = 0.1 * std::sin(3.0 * soil.mesh().x[n]) * std::cos(2.0 * soil.mesh().y[n]);
  SoilSystem system(soil);
  CentralDifference integrator(TimeStepControl{});
  integrator.initialize(system, 0.0);
  for (auto _ : state) integrator.step(system);
  state.counters["elements"] = double(soil.element_count());
  state.counters["threads"] = threads;
  state.counters["elem_updates/s"] =
      benchmark::Counter(double(soil.element_count()) * double(state.iterations()), benchmark::Counter::kIsRate);
}

// Arguments: elements along x, elements along y, threads (0 = all processors).
BENCHMARK(BM_SoilStep)
    ->Args({100, 25, 1})->Args({100, 25, 0})
    ->Args({400, 100, 1})->Args({400, 100, 0})
    ->Args({1600, 400, 1})->Args({1600, 400, 0})
    ->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
