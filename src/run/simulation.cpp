#include "run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "gear/landing_gear.hpp"
#include "grid/soil_mesh.hpp"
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
  if (scenario_.domain.follow_wheel) make_following_window();
  const SurfaceProfile surface(soil_->mesh());
  front_x_ = surface.front();
  rear_x_ = surface.rear();
  last_surface_node_ = int(surface.size()) - 1;
  wheels_.reserve(scenario_.wheels.size());
  for (const WheelSpec& spec : scenario_.wheels)
    if (spec.wheel.enabled) add_wheel(spec, surface);
  const SolverParameters& p = scenario_.solver;
  integrator_ = make_integrator(p.integrator, p.time_step, p.beta, p.gamma);
  integrator_->initialize(*system_, 0.0);
  initial_stable_dt_ = integrator_->stable_dt();
  if (window_) {
    for (WheelInstance& w : wheels_) window_contacts_.push_back(w.contact.get());
    if (!wheels_.empty()) start_x_ = wheels_.front().wheel->x();
    const DofLayout layout(system_->dof_blocks());
    const std::vector<double*> v = integrator_->carried_velocities();
    if (!v.empty()) window_vx_ = v[layout.index("soil.x")], window_vy_ = v[layout.index("soil.y")];
  }
  if (scenario_.soil.mesh_motion == MeshMotion::ale) {
    ale_ = std::make_unique<AleRemapper>(*soil_, p.ale);
    ale_contacts_ = contacts();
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

void Simulation::add_wheel(const WheelSpec& spec, const SurfaceProfile& surface) {
  const std::string table = spec.instance.named() ? "[[wheels]] " + spec.instance.name() : "[wheel]";
  WheelInstance w;
  w.spec = &spec;
  try {
    w.wheel = std::make_unique<RigidWheel>(spec.wheel, soil_->settings().gravity, surface, spec.instance);
    w.contact = std::make_unique<SoilContactInterface>(*w.wheel, scenario_.contact, surface,
                                                       window_ ? &window_->runway() : nullptr);
  } catch (const std::invalid_argument& e) {
    throw InputError(table + ": " + e.what());
  }
  system_->add_body(*w.wheel);
  if (spec.wheel.motion == WheelMotion::gear) {
    try {
      LandingGear gear = attach_landing_gear(*w.wheel, spec.gear, spec.wheel.mass, soil_->settings().gravity);
      w.sprung = std::move(gear.sprung);
      w.strut = std::move(gear.strut);
    } catch (const std::invalid_argument& e) {
      throw InputError((spec.instance.named() ? table + " [wheels.gear]" : std::string("[gear]")) + ": " + e.what());
    }
    system_->add_body(*w.sprung);
    system_->add_coupling(*w.strut);
  }
  system_->add_coupling(*w.contact);
  wheels_.push_back(std::move(w));
}

std::vector<const SoilContactInterface*> Simulation::contacts() const {
  std::vector<const SoilContactInterface*> c;
  for (const WheelInstance& w : wheels_) c.push_back(w.contact.get());
  return c;
}

void Simulation::make_following_window() {
  // model.md 2.11: a soil of whole per-element arrays whose entering columns start as the soil did.
  const DomainParameters& d = scenario_.domain;
  if (d.surface_curve && soil_->constitutive_model().history_from_initial_stress())
    throw InputError("domain.follow_wheel = true on a [domain.surface] curve needs a soil model whose history does "
                     "not depend on its initial stress: soil.model = \"" + scenario_.soil_model.model +
                     "\" sets each element's history (its preconsolidation) from it at the start, which an entering "
                     "column of an uneven strip does not repeat (model.md 2.11); use a flat surface or another model");
  window_ = std::make_unique<FollowingWindow>(column_mesher(scenario_), *soil_, *d.runway_length, d.lead());
}

void Simulation::window_moved() {
  const StructuredMesh& mesh = soil_->mesh();
  rear_x_ = mesh.x[mesh.node(0, 0)];
  front_x_ = mesh.x[mesh.node(mesh.imax, 0)];
}

bool Simulation::shift_window() {
  if (!window_) throw std::logic_error("Simulation::shift_window: the domain does not follow the wheel");
  if (trailing_patch_node() <= 1 || !window_->shift(*soil_, window_contacts_, window_vx_, window_vy_, ale_.get())) return false;
  window_moved();
  return true;
}

int Simulation::trailing_patch_node() const {
  int trailing = last_surface_node_;
  for (const WheelInstance& w : wheels_)
    for (const ContactNodeReport& c : w.contact->contact_nodes()) trailing = std::min(trailing, c.i);
  return trailing;
}

void Simulation::follow_the_wheels() {
  // The front of the leading wheel's contact patch (its lowest point in flight).
  double leading = -HUGE_VAL;
  for (const WheelInstance& w : wheels_) {
    const std::vector<ContactNodeReport>& patch = w.contact->contact_nodes();
    if (patch.empty()) leading = std::max(leading, w.wheel->surface().lowest_point().x);
    for (const ContactNodeReport& c : patch) leading = std::max(leading, c.x);
  }
  if (wheels_.empty() || window_->after_step(*soil_, leading, trailing_patch_node(), window_contacts_, window_vx_, window_vy_, ale_.get()) == 0)
    return;
  window_moved();
}

void Simulation::step() {
  integrator_->step(*system_);
  ++steps_;
  if (ale_) ale_->after_step(steps_, *soil_, ale_contacts_, ale_vx_, ale_vy_);
  if (window_) follow_the_wheels();
}

std::optional<std::string> Simulation::stop_reason() const {
  if (integrator_->time() >= scenario_.solver.end_time * (1.0 - 1e-12)) return "end time reached";
  if (steps_ >= scenario_.solver.max_steps) return "max_steps reached";
  if (window_)
    if (auto reason = window_->stop_reason(wheels_.empty() ? 0.0 : wheels_.front().wheel->x() - start_x_))
      return reason;
  return domain_end_reason();
}

// The end of the domain as a contact sees it (model.md 8): the contact patch touches the first or
// last surface node, or, with no node in contact, the rim's lowest point is at or beyond an end.
// The rest of the rim may hang over the end: a wheel larger than the domain is fine while its
// patch is inside. The first wheel (in the scenario's order) at an end stops the run.
std::optional<std::pair<const WheelInstance*, std::string>> Simulation::domain_end() const {
  for (const WheelInstance& w : wheels_) {
    const std::string whose = w.instance().label("wheel") + "'s";
    const std::vector<ContactNodeReport>& patch = w.contact->contact_nodes();
    if (!patch.empty()) {
      const auto [rear, front] = std::minmax_element(
          patch.begin(), patch.end(),
          [](const ContactNodeReport& a, const ContactNodeReport& b) { return a.i < b.i; });
      if (front->i + (front->edge != 0.0 ? 1 : 0) >= last_surface_node_)
        return std::pair{&w, "the " + whose + " contact patch reached the front end of the domain (surface node " +
                                 std::to_string(last_surface_node_) + ")"};
      if (rear->i <= 0)
        return std::pair{&w, "the " + whose + " contact patch reached the rear end of the domain (surface node 0)"};
      continue;
    }
    const double x_lowest = w.wheel->surface().lowest_point().x;
    if (x_lowest >= front_x_)
      return std::pair{&w, "the " + whose + " lowest point passed the front end of the domain in flight"};
    if (x_lowest <= rear_x_)
      return std::pair{&w, "the " + whose + " lowest point passed the rear end of the domain in flight"};
  }
  return std::nullopt;
}

std::optional<std::string> Simulation::domain_end_reason() const {
  if (const auto end = domain_end()) return end->second;
  return std::nullopt;
}

std::string Simulation::no_step_message(const std::string& reason) const {
  std::string message = "the run would take no step: " + reason + " at t = 0";
  if (const auto end = domain_end()) {
    const InstanceName& name = end->first->instance();
    const std::string keys = name.named() ? "the touchdown_x or touchdown_node of [[wheels]] " + name.name()
                                          : std::string("wheel.touchdown_x or wheel.touchdown_node");
    message += "; the " + name.label("wheel") + "'s" +
               " lowest point starts at x = " + std::to_string(end->first->wheel->surface().lowest_point().x) +
               " m on a surface from x = " + std::to_string(rear_x_) + " to " + std::to_string(front_x_) +
               " m: move it inside with " + keys;
  }
  return message;
}

long long Simulation::run_until(double t) {
  const long long start = steps_;
  while (integrator_->time() < t * (1.0 - 1e-12) && !stop_reason()) step();
  return steps_ - start;
}

std::vector<SurfaceNodeState> Simulation::surface_state() const {
  std::vector<SurfaceNodeState> out;
  if (window_)
    for (const SoilModel::DepartedSurfaceNode& d : window_->departed())
      out.push_back({d.x0, d.x0 + d.ux, d.ux, d.uy, d.y0});
  const std::vector<SurfaceNodeState> inside = wheelsoil::surface_state(*soil_);
  out.insert(out.end(), inside.begin(), inside.end());
  return out;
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
  if (window_) {
    window_->visit(a);
    a.value("window.start_x", start_x_);
    window_moved();
  }
  // A named wheel's parts' records carry its name (InstanceName), so that two wheels' records
  // cannot be exchanged.
  for (Body* b : system_->bodies()) {
    ArchivePrefix prefix(a, b->history_prefix());
    b->visit(a);
  }
  for (Coupling* c : system_->couplings()) {
    ArchivePrefix prefix(a, c->history_prefix());
    c->visit(a);
  }
}

}  // namespace wheelsoil
