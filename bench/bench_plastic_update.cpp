// The constitutive update alone (ConstitutiveModel::update_stress) against the fraction of the
// elements that yield (issue: plastic soils at the elastic soil's speed). 40000 elements (a
// 400 x 100 soil) in blocks of one 400-element row, one thread, under updated-Lagrangian
// kinematics (a spin increment). The soil is Tresca with c = 10 kPa at a mean stress of -20 kPa:
// the yielding elements sit on the surface (deviator 2c) and take a deviatoric strain increment
// outward every update, so they return every time; the others sit at half the strength and take
// a volumetric increment of alternating sign, so they stay elastic. Arguments: the model (0 sls,
// 1 mohr-coulomb, 2 drucker-prager, 3 sls-mohr-coulomb) and the percentage of yielding elements
// (0, 2, 10, 50, 100); counter "yielding" is the fraction that returned in the last update.
//   build/release/wheelsoil_bench --benchmark_filter=BM_PlasticUpdate --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <vector>

#include "material/model_factory.hpp"
#include "material/plastic_state.hpp"

namespace {

using namespace wheelsoil;

constexpr std::size_t kElements = 40000, kRow = 400;
constexpr double kCohesion = 10e3, kMean = -20e3;

std::unique_ptr<ConstitutiveModel> bench_model(int index) {
  const char* names[] = {"sls", "mohr-coulomb", "drucker-prager", "sls-mohr-coulomb"};
  SoilModelParameters p;
  p.model = names[index];
  for (const ParameterKey& k : constitutive_models().at(p.model, "soil model").info.keys) {
    if (!k.default_word.empty())
      p.values.set_word(k.name, k.default_word);
    else
      p.values.set_number(k.name, k.fallback);
  }
  if (index > 0) p.values.set_number("cohesion", kCohesion), p.values.set_number("friction_angle", 0.0);
  return make_constitutive_model(p);
}

void BM_PlasticUpdate(benchmark::State& state) {
  std::unique_ptr<ConstitutiveModel> model = bench_model(int(state.range(0)));
  model->allocate_history(kElements);
  const std::size_t every = state.range(1) > 0 ? std::size_t(100 / state.range(1)) : kElements + 1;
  std::vector<double> exx(kElements), eyy(kElements), exy(kElements), sxx(kElements), syy(kElements),
      sxy(kElements), szz(kElements, kMean), dexx(kElements), deyy(kElements), dexy(kElements, 0.0),
      spin(kElements, 1e-7), area(kElements, 1e-3);
  std::vector<bool> yields(kElements);
  for (std::size_t e = 0; e < kElements; ++e) {
    yields[e] = state.range(1) > 0 && e % every == 0;
    const double half_deviator = yields[e] ? kCohesion : 0.5 * kCohesion;
    sxx[e] = kMean + half_deviator, syy[e] = kMean - half_deviator;
  }
  ElementFields f{exx.data(), eyy.data(), exy.data(), sxx.data(), syy.data(), sxy.data(), szz.data()};
  double sign = 1.0;
  for (auto _ : state) {
    for (std::size_t e = 0; e < kElements; ++e) {
      dexx[e] = yields[e] ? 1e-5 : sign * 1e-6;
      deyy[e] = yields[e] ? -1e-5 : sign * 1e-6;
    }
    sign = -sign;
    for (std::size_t begin = 0; begin < kElements; begin += kRow) {
      StrainIncrementBlock b;
      b.begin = begin, b.end = begin + kRow;
      b.dexx = dexx.data() + begin, b.deyy = deyy.data() + begin, b.dexy = dexy.data() + begin;
      b.spin_dt = spin.data() + begin, b.area = area.data(), b.dt = 1e-4;
      model->update_stress(b, f);
    }
    benchmark::DoNotOptimize(sxx.data());
  }
  if (const PlasticState* plastic = model->plastic_state()) {
    double yielding = 0.0;
    for (std::size_t e = 0; e < kElements; ++e) yielding += plastic->yielding()[e];
    state.counters["yielding"] = yielding / double(kElements);
  }
  state.SetLabel(model->name());
  state.counters["elem_updates/s"] =
      benchmark::Counter(double(kElements) * double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PlasticUpdate)
    ->Args({0, 0})
    ->ArgsProduct({{1, 2, 3}, {0, 2, 10, 50, 100}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
