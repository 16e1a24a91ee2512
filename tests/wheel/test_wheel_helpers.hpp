#pragma once
// Shared by the wheel tests (tests/test_wheel_*.cpp): a wheel-soil run assembled from a scenario
// exactly as run/simulation.cpp does (mesh, soil, wheel, SoilSystem(soil, &wheel), integrator),
// but stepped by the test so that it can look at every step.
#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"
#include "wheel/wheel_soil_contact.hpp"

namespace wheelsoil::testing {

// The reference landing (SPEC 8) with `--set` style overrides.
inline Scenario wheel_scenario(const std::vector<std::string>& overrides) {
  return parse_scenario("", "wheel_test.toml", overrides);
}

struct WheelRig {
  Scenario scenario;
  std::unique_ptr<SoilModel> soil;
  std::unique_ptr<WheelSoilContact> wheel;
  std::unique_ptr<SoilSystem> system;
  std::unique_ptr<Integrator> integrator;

  explicit WheelRig(Scenario s) : scenario(std::move(s)) {
    soil = std::make_unique<SoilModel>(build_mesh(scenario), make_constitutive_model(scenario.soil_model),
                                       scenario.soil, scenario.boundaries);
    wheel = std::make_unique<WheelSoilContact>(scenario.wheel, scenario.contact, *soil);
    system = std::make_unique<SoilSystem>(*soil, wheel.get());
    const SolverParameters& p = scenario.solver;
    integrator = make_integrator(p.integrator, p.time_step, p.beta, p.gamma);
    integrator->initialize(*system, 0.0);
  }
  void step() { integrator->step(*system); }
  double time() const { return integrator->time(); }
  bool done() const { return integrator->time() >= scenario.solver.end_time * (1.0 - 1e-12); }
};

}  // namespace wheelsoil::testing
