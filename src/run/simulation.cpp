#include "run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "output/history.hpp"
#include "output/output_files.hpp"
#include "output/run_outputs.hpp"
#include "output/summary.hpp"
#include "run/interrupt.hpp"
#include "run/results_tracker.hpp"
#include "run/run_guards.hpp"
#include "scenario/input_error.hpp"
#include "wheelsoil/version.hpp"

namespace wheelsoil {

Simulation::Simulation(Scenario scenario) : scenario_(std::move(scenario)) {
  try {
    soil_ = std::make_unique<SoilModel>(build_mesh(scenario_), make_constitutive_model(scenario_.soil_model),
                                        scenario_.soil, scenario_.boundaries);
  } catch (const InvertedElementError& e) {
    throw InputError(std::string("the soil mesh is not valid: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("the scenario cannot be run: ") + e.what());
  }
  system_ = std::make_unique<SoilSystem>(*soil_);
  const SurfaceProfile surface(soil_->mesh());
  front_x_ = surface.front();
  if (scenario_.wheel.enabled) {
    try {
      wheel_ = std::make_unique<RigidWheel>(scenario_.wheel, soil_->settings().gravity, surface);
      contact_ = std::make_unique<SoilContactInterface>(*wheel_, scenario_.contact, *soil_);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("[wheel]: ") + e.what());
    }
    system_->add_body(*wheel_);
    system_->add_coupling(*contact_);
  }
  const SolverParameters& p = scenario_.solver;
  integrator_ = make_integrator(p.integrator, p.time_step, p.beta, p.gamma);
  integrator_->initialize(*system_, 0.0);
  initial_stable_dt_ = integrator_->stable_dt();
  if (p.time_step.fixed_dt && *p.time_step.fixed_dt > initial_stable_dt_)
    throw InputError("key 'solver.dt': expected a time step at most the stability limit " +
                     std::to_string(initial_stable_dt_) + " s (docs/model.md 2.6); found " +
                     std::to_string(*p.time_step.fixed_dt) + " s");
}

Simulation::~Simulation() = default;

void Simulation::step() {
  integrator_->step(*system_);
  ++steps_;
}

std::optional<std::string> Simulation::stop_reason() const {
  if (integrator_->time() >= scenario_.solver.end_time * (1.0 - 1e-12)) return "end time reached";
  if (steps_ >= scenario_.solver.max_steps) return "max_steps reached";
  if (wheel_ && wheel_->x() + wheel_->radius() >= front_x_) return "the wheel reached the front end of the domain";
  return std::nullopt;
}

long long Simulation::run_until(double t) {
  const long long start = steps_;
  while (integrator_->time() < t * (1.0 - 1e-12) && !stop_reason()) step();
  return steps_ - start;
}

HistoryRecord Simulation::history_record() const { return make_history_record(time(), *system_); }

double Simulation::kinetic_energy() const {
  double ke = soil_->kinetic_energy();
  for (const Body* b : system_->bodies()) ke += b->kinetic_energy();
  return ke;
}

nlohmann::json Simulation::derived() const {
  nlohmann::json d;
  d["dt"] = integrator_->next_dt();
  d["stable_dt"] = initial_stable_dt_;
  d["c_d"] = soil_->dilatational_wave_speed();
  d["c_s"] = soil_->shear_wave_speed();
  d["elements"] = soil_->element_count();
  d["nodes"] = soil_->node_count();
  double mass = 0.0;
  for (double mk : soil_->nodes().mass) mass += mk;
  d["soil_mass_per_width"] = mass;
  for (const auto& [name, value] : soil_->constitutive_model().derived_quantities()) d[name] = value;
  return d;
}

std::uint64_t Simulation::scenario_hash() const {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : scenario_.inputs.dump()) h = (h ^ c) * 1099511628211ULL;
  return h;
}

void Simulation::visit(Archive& a) {
  a.value("simulation.steps", steps_);
  integrator_->visit(a);
  soil_->visit(a);
  for (Body* b : system_->bodies()) b->visit(a);
  for (Coupling* c : system_->couplings()) c->visit(a);
}

}  // namespace wheelsoil
