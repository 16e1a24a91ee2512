// Speed of one full soil time step (element pass, boundaries, node pass, velocity update,
// hour-glass correction, displacement update) with the source's viscoelastic soil A, Last-Harkness
// hour-glass control and transmitting sides, on meshes of 100x25, 400x100 and 1600x400 elements.
// Reports element updates per second (counter "elem_updates/s") for 1 thread and for all threads.
// BM_SoilStepControls times the same step at 400x100 with each hour-glass control and both
// kinematics (docs/model.md 2.2, 2.7): the defaults of a scenario that names none are
// updated-Lagrangian kinematics with Flanagan-Belytschko hour-glass forces.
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

void run_soil_step(benchmark::State& state, int nx, int ny, int threads, const SoilSettings& settings) {
  omp_set_num_threads(threads);
  StructuredMesh mesh = make_rectangular_mesh(3.658 * nx / 44.0, 1.219 * ny / 9.0, nx + 1, ny + 1, 0.0, 0.3 * 9.0 / ny);
  SoilModel soil(std::move(mesh), std::make_unique<StandardLinearSolid>(StandardLinearSolidParameters{}),
                 settings, BoundaryConditions{});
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

void BM_SoilStep(benchmark::State& state) {
  const int threads = state.range(2) == 0 ? omp_get_num_procs() : int(state.range(2));
  run_soil_step(state, int(state.range(0)), int(state.range(1)), threads, SoilSettings{});
}

// Arguments: hour-glass control (0 last-harkness, 1 flanagan-belytschko, 2 its viscous form),
// kinematics (0 small strain, 1 updated Lagrangian); 400 x 100 elements, one thread.
void BM_SoilStepControls(benchmark::State& state) {
  SoilSettings settings;
  const HourglassControl controls[] = {HourglassControl::last_harkness, HourglassControl::flanagan_belytschko,
                                       HourglassControl::flanagan_belytschko_viscous};
  settings.hourglass = controls[state.range(0)];
  settings.hourglass_strength = default_hourglass_strength(settings.hourglass);
  settings.kinematics = state.range(1) == 0 ? Kinematics::small_strain : Kinematics::updated_lagrangian;
  run_soil_step(state, 400, 100, 1, settings);
}

// Arguments: elements along x, elements along y, threads (0 = all processors).
BENCHMARK(BM_SoilStep)
    ->Args({100, 25, 1})->Args({100, 25, 0})
    ->Args({400, 100, 1})->Args({400, 100, 0})
    ->Args({1600, 400, 1})->Args({1600, 400, 0})
    ->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SoilStepControls)
    ->Args({0, 0})->Args({1, 0})->Args({2, 0})->Args({0, 1})->Args({1, 1})->Args({2, 1})
    ->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
