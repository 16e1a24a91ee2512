// Speed of one full soil time step (element pass, boundaries, node pass, velocity update,
// hour-glass forces, displacement update) with the source's viscoelastic soil A and transmitting
// sides, under the defaults of a scenario that names neither (updated-Lagrangian kinematics,
// Flanagan-Belytschko stiffness hour-glass forces, s = 0.1), on meshes of 100x25 to 1600x400
// elements. Reports element updates per second (counter "elem_updates/s") for 1 and 2 threads.
// BM_SoilStepControls times the same step at 400x100 with each hour-glass control and both
// kinematics (docs/model.md 2.2, 2.7): the defaults of a scenario that names none are
// updated-Lagrangian kinematics with Flanagan-Belytschko hour-glass forces. BM_SoilStepModels
// times the default step with each soil model, the elasto-plastic ones yielding.
//   build/release/wheelsoil_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "material/model_factory.hpp"
#include "material/plastic_state.hpp"
#include "material/standard_linear_solid.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"

namespace {

using namespace wheelsoil;

void run_soil_step(benchmark::State& state, int nx, int ny, int threads,
                   const SoilSettings& settings,
                   std::unique_ptr<ConstitutiveModel> model = nullptr) {
  omp_set_num_threads(threads);
  StructuredMesh mesh = make_rectangular_mesh(3.658 * nx / 44.0, 1.219 * ny / 9.0, nx + 1, ny + 1,
                                              0.0, 0.3 * 9.0 / ny);
  if (!model) model = std::make_unique<StandardLinearSolid>(StandardLinearSolidParameters{});
  SoilModel soil(std::move(mesh), std::move(model), settings, BoundaryConditions{});
  // A smooth initial velocity field so that every element strains.
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    soil.nodes().vy[n] = 0.1 * std::sin(3.0 * soil.mesh().x[n]) * std::cos(2.0 * soil.mesh().y[n]);
  SoilSystem system(soil);
  CentralDifference integrator(TimeStepControl{});
  integrator.initialize(system, 0.0);
  for (auto _ : state) integrator.step(system);
  state.counters["elements"] = double(soil.element_count());
  if (const PlasticState* plastic = soil.constitutive_model().plastic_state()) {
    double yielding = 0.0;  // fraction of the elements that returned in the last step
    for (std::size_t e = 0; e < soil.element_count(); ++e) yielding += plastic->yielding()[e];
    state.counters["yielding"] = yielding / double(soil.element_count());
  }
  state.counters["threads"] = threads;
  state.counters["elem_updates/s"] = benchmark::Counter(
      double(soil.element_count()) * double(state.iterations()), benchmark::Counter::kIsRate);
}

// The settings of a scenario that names no hour-glass control and no kinematics: SoilSettings'
// defaults, which the scenario reader takes.
SoilSettings scenario_defaults() { return SoilSettings{}; }

void BM_SoilStep(benchmark::State& state) {
  run_soil_step(state, int(state.range(0)), int(state.range(1)), int(state.range(2)),
                scenario_defaults());
}

// Arguments: hour-glass control (0 last-harkness, 1 flanagan-belytschko, 2 its viscous form),
// kinematics (0 small strain, 1 updated Lagrangian); 400 x 100 elements, one thread.
void BM_SoilStepControls(benchmark::State& state) {
  SoilSettings settings;
  const HourglassControl controls[] = {HourglassControl::last_harkness,
                                       HourglassControl::flanagan_belytschko,
                                       HourglassControl::flanagan_belytschko_viscous};
  settings.hourglass = controls[state.range(0)];
  settings.hourglass_strength = default_hourglass_strength(settings.hourglass);
  settings.kinematics =
      state.range(1) == 0 ? Kinematics::small_strain : Kinematics::updated_lagrangian;
  run_soil_step(state, 400, 100, 1, settings);
}

// The soil models at 400 x 100, one thread, with the defaults of a scenario (updated Lagrangian,
// Flanagan-Belytschko): 0 sls (soil A), 1 mohr-coulomb, 2 drucker-prager, 3 sls-mohr-coulomb. The
// plastic soils have a cohesion of 1 kPa (Tresca): the geostatic deviator of the 1.2 m deep soil
// exceeds it below about 0.2 m, so most elements return to the surface in every step.
void BM_SoilStepModels(benchmark::State& state) {
  const SoilSettings settings = scenario_defaults();
  const char* names[] = {"sls", "mohr-coulomb", "drucker-prager", "sls-mohr-coulomb"};
  SoilModelParameters p;
  p.model = names[state.range(0)];
  for (const ParameterKey& k : constitutive_models().at(p.model, "soil model").info.keys) {
    if (!k.default_word.empty())
      p.values.set_word(k.name, k.default_word);
    else
      p.values.set_number(k.name, k.fallback);
  }
  if (state.range(0) > 0) p.values.set_number("cohesion", 1e3);
  state.SetLabel(names[state.range(0)]);
  run_soil_step(state, 400, 100, 1, settings, make_constitutive_model(p));
}

// Arguments: elements along x, elements along y, threads.
BENCHMARK(BM_SoilStep)
    ->Args({100, 25, 1})
    ->Args({100, 25, 2})
    ->Args({200, 50, 1})
    ->Args({200, 50, 2})
    ->Args({360, 80, 1})  // the grid of the whole-run figures (docs/performance.md)
    ->Args({360, 80, 2})
    ->Args({400, 100, 1})
    ->Args({400, 100, 2})
    ->Args({800, 200, 1})
    ->Args({800, 200, 2})
    ->Args({1600, 400, 1})
    ->Args({1600, 400, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_SoilStepControls)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_SoilStepModels)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
