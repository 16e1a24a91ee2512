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
  rear_x_ = surface.rear();
  last_surface_node_ = int(surface.size()) - 1;
  if (scenario_.wheel.enabled) {
    try {
      wheel_ = std::make_unique<RigidWheel>(scenario_.wheel, soil_->settings().gravity, surface);
      contact_ = std::make_unique<SoilContactInterface>(*wheel_, scenario_.contact, surface);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("[wheel]: ") + e.what());
    }
    system_->add_body(*wheel_);
    if (scenario_.wheel.motion == WheelMotion::gear) attach_landing_gear();
    system_->add_coupling(*contact_);
  }
  const SolverParameters& p = scenario_.solver;
  integrator_ = make_integrator(p.integrator, p.time_step, p.beta, p.gamma);
  integrator_->initialize(*system_, 0.0);
  initial_stable_dt_ = integrator_->stable_dt();
  if (scenario_.soil.mesh_motion == MeshMotion::ale) {
    ale_ = std::make_unique<AleRemapper>(*soil_, p.ale);
    const DofLayout layout(system_->dof_blocks());
    const std::vector<double*> v = integrator_->carried_velocities();
    if (v.empty()) throw InputError("solver.mesh_motion = \"ale\" needs solver.integrator = \"central-difference\"");
    ale_vx_ = v[layout.index("soil.x")], ale_vy_ = v[layout.index("soil.y")];
  }
  if (p.time_step.fixed_dt && *p.time_step.fixed_dt > initial_stable_dt_)
    throw InputError("key 'solver.dt': expected a time step at most the stability limit " +
                     std::to_string(initial_stable_dt_) + " s (docs/model.md 2.6); found " +
                     std::to_string(*p.time_step.fixed_dt) + " s");
  // A run that could not take its first step would write an empty result and call it completed.
  if (const auto reason = stop_reason()) throw InputError(no_step_message(*reason));
}

Simulation::~Simulation() = default;

void Simulation::attach_landing_gear() {
  // docs/model.md 5.5: both masses start at the touch-down velocity with the strut extended, at
  // rest against its top-out stop under the flight load: with lift L on the sprung mass the two
  // fall together with a = ((m_s + m_w) g - L) / (m_s + m_w), so the strut holds the wheel with
  // F = m_w (a - g) = -m_w L / (m_s + m_w) (tension), which the stop carries at the stroke
  // s_0 = (F - A_a p_0) / k_e.
  const GearParameters& g = scenario_.gear;
  const double b = scenario_.wheel.width, gravity = soil_->settings().gravity;
  const double mw = scenario_.wheel.mass, ms = g.sprung_mass, lift = g.lift_factor * ms * gravity;
  wheel_->attach_gear(ms / b, g.horizontal_force / b, (ms + mw) * gravity / b);
  const double flight_force = -mw * lift / (ms + mw);
  const double s0 = (flight_force - g.strut.preload()) / g.strut.end_stop_stiffness;
  wheel_->set_axle_force(flight_force / b);
  try {
    sprung_ = std::make_unique<SprungMass>(ms / b, (ms * gravity - lift) / b, wheel_->y() + s0, wheel_->vy());
    strut_ = std::make_unique<StrutCoupling>(*wheel_, *sprung_, g.strut, b);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("[gear]: ") + e.what());
  }
  system_->add_body(*sprung_);
  system_->add_coupling(*strut_);
}

void Simulation::step() {
  integrator_->step(*system_);
  ++steps_;
  if (ale_) ale_->after_step(steps_, *soil_, contact_.get(), ale_vx_, ale_vy_);
}

std::optional<std::string> Simulation::stop_reason() const {
  if (integrator_->time() >= scenario_.solver.end_time * (1.0 - 1e-12)) return "end time reached";
  if (steps_ >= scenario_.solver.max_steps) return "max_steps reached";
  return domain_end_reason();
}

// The end of the domain as the contact sees it (model.md 8): the contact patch touches the first
// or last surface node, or, with no node in contact, the rim's lowest point is at or beyond an
// end. The rest of the rim may hang over the end: a wheel larger than the domain is fine while
// its patch is inside.
std::optional<std::string> Simulation::domain_end_reason() const {
  if (!wheel_) return std::nullopt;
  const std::vector<ContactNodeReport>& patch = contact_->contact_nodes();
  if (!patch.empty()) {
    const auto [rear, front] = std::minmax_element(
        patch.begin(), patch.end(),
        [](const ContactNodeReport& a, const ContactNodeReport& b) { return a.i < b.i; });
    if (front->i + (front->edge != 0.0 ? 1 : 0) >= last_surface_node_)
      return "the wheel's contact patch reached the front end of the domain (surface node " +
             std::to_string(last_surface_node_) + ")";
    if (rear->i <= 0)
      return "the wheel's contact patch reached the rear end of the domain (surface node 0)";
    return std::nullopt;
  }
  const double x_lowest = wheel_->surface().lowest_point().x;
  if (x_lowest >= front_x_)
    return "the wheel's lowest point passed the front end of the domain in flight";
  if (x_lowest <= rear_x_)
    return "the wheel's lowest point passed the rear end of the domain in flight";
  return std::nullopt;
}

std::string Simulation::no_step_message(const std::string& reason) const {
  std::string message = "the run would take no step: " + reason + " at t = 0";
  if (domain_end_reason())
    message += "; the wheel's lowest point starts at x = " +
               std::to_string(wheel_->surface().lowest_point().x) +
               " m on a surface from x = " + std::to_string(rear_x_) + " to " +
               std::to_string(front_x_) +
               " m: move it inside with wheel.touchdown_x or wheel.touchdown_node";
  return message;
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
  if (ale_) {  // model.md 2.10
    const AleRecord& r = ale_->record();
    d["ale_remaps"] = r.remaps;
    d["ale_triggered_remaps"] = r.triggered;
    d["ale_returned_to_yield"] = r.returned_to_yield;
    d["ale_max_courant"] = r.max_courant;
  }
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
  if (ale_) ale_->visit(a);
  for (Body* b : system_->bodies()) b->visit(a);
  for (Coupling* c : system_->couplings()) c->visit(a);
}

}  // namespace wheelsoil
