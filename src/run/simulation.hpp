#pragma once
// One run of a scenario: builds the mesh, the soil, the integrator and the scenario's wheels, each
// a rigid wheel with its contact interface and, on a landing gear, its sprung mass and strut;
// advances in time (step, run_until) and, in run(), writes the
// outputs (docs/model.md 10, 12).
//
// run() goes through short phases: open the outputs (a new run directory, or the one a
// checkpoint continues), advance with the step outputs, run guards, signals and checkpoints, and
// finish (the last state, summary.json). A failure inside the loop stops the run with a status
// "stopped: <reason>" after the outputs written so far are flushed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/surface_rut.hpp"
#include "run/ale_remapper.hpp"
#include "run/checkpoint.hpp"
#include "run/following_window.hpp"
#include "run/progress_line.hpp"
#include "scenario/scenario.hpp"
#include "solver/history_record.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"
#include "wheel/rigid_wheel.hpp"
#include "gear/sprung_mass.hpp"
#include "gear/strut_coupling.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

// One wheel of a run and the parts that belong to it, named after it (InstanceName).
struct WheelInstance {
  const WheelSpec* spec;  // its parameters, in the simulation's scenario
  std::unique_ptr<RigidWheel> wheel;
  std::unique_ptr<SoilContactInterface> contact;
  std::unique_ptr<SprungMass> sprung;    // wheel.motion = "gear" only
  std::unique_ptr<StrutCoupling> strut;  // wheel.motion = "gear" only
  const InstanceName& instance() const { return wheel->instance(); }
};

struct RunOptions {
  std::filesystem::path directory;  // empty: the scenario's output.directory
  bool overwrite = false;
  ProgressMode progress = ProgressMode::off;  // a progress line on stderr (run/progress_line.hpp)
  int threads = 0;        // 0: OpenMP default
  std::optional<double> checkpoint_every;  // simulated seconds between checkpoints
  bool restart = false;   // continue from directory/checkpoint.bin
  bool handle_signals = true;  // stop cleanly on SIGINT and SIGTERM
  // Asked after every step: null to go on, or why the caller stops the run (the Python API's
  // KeyboardInterrupt), which then stops as a signal would: "interrupted", with a checkpoint.
  std::function<const char*()> stop_requested;
  // Called with each history row as it is written (the Python API keeps them in memory).
  std::function<void(const HistoryRecord&)> on_history_row;
};

struct RunOutcome {
  std::string status;  // "completed", "stopped: <reason>" or "interrupted"
  std::string end_reason;  // why a completed run ended (end time, max steps, domain end)
  long long steps = 0;
  double end_time = 0.0;
  double wall_seconds = 0.0;
  std::filesystem::path directory;
  // Warnings about the results of the run (the hour-glass energy ratio), also in summary.json.
  std::vector<std::string> warnings;
  // A restart of a run whose summary.json says "completed": nothing was computed or written.
  bool already_completed = false;
  bool ok() const { return status == "completed"; }
};

class Simulation {
 public:
  // Throws InputError for a scenario that cannot be run (e.g. a fixed dt above the stability
  // limit, or a wheel that starts at an end of the domain, so that no step could be taken).
  explicit Simulation(Scenario scenario);
  ~Simulation();

  // Advances one time step. Throws InvertedElementError when an element inverts.
  void step();
  // With a window that follows the wheel (domain.follow_wheel), shifts it by one column now, as a
  // step does when the leading wheel nears its front; false when the runway has no column left.
  // Throws std::logic_error for a fixed domain.
  bool shift_window();
  // Steps until the time reaches `t` or the run cannot go on (stop_reason()); the steps taken.
  long long run_until(double t);
  // Why the run cannot take another step: the end time, max_steps, or a wheel at an end of the
  // domain (its contact patch on the first or last surface node, or in flight its lowest point
  // beyond an end; model.md 8); nothing while it can.
  std::optional<std::string> stop_reason() const;
  double time() const { return integrator_->time(); }
  // The stable time step of the initial mesh (safety 1), s: the run guards' reference.
  double initial_stable_dt() const { return initial_stable_dt_; }
  long long steps() const { return steps_; }
  // The history row of the current state.
  HistoryRecord history_record() const;
  // The surface the run leaves (surface.csv): every surface node of the window and, with a window
  // that follows the wheel, before them those that left it, in runway order.
  std::vector<SurfaceNodeState> surface_state() const;
  // Kinetic energy of the soil and the bodies with the evaluation velocities, J/m.
  double kinetic_energy() const;

  const Scenario& scenario() const { return scenario_; }
  SoilModel& soil() { return *soil_; }
  const SoilModel& soil() const { return *soil_; }
  // Every wheel of the run, in the scenario's order (none: the soil alone).
  const std::vector<WheelInstance>& wheels() const { return wheels_; }
  // Every wheel's contact, in the same order.
  std::vector<const SoilContactInterface*> contacts() const;
  // The first wheel and its parts (null without a wheel; a landing gear's null otherwise).
  const RigidWheel* wheel() const { return wheels_.empty() ? nullptr : wheels_.front().wheel.get(); }
  const SoilContactInterface* contact() const { return wheels_.empty() ? nullptr : wheels_.front().contact.get(); }
  const SprungMass* sprung_mass() const { return wheels_.empty() ? nullptr : wheels_.front().sprung.get(); }
  const StrutCoupling* strut() const { return wheels_.empty() ? nullptr : wheels_.front().strut.get(); }
  // What the remaps of an ALE soil did (null for a Lagrangian soil).
  const AleRecord* ale_record() const { return ale_ ? &ale_->record() : nullptr; }
  // The window that follows the wheel (domain.follow_wheel, model.md 2.11); null for a fixed
  // domain.
  const FollowingWindow* window() const { return window_.get(); }
  Integrator& integrator() { return *integrator_; }
  const Integrator& integrator() const { return *integrator_; }
  SoilSystem& system() { return *system_; }
  // Derived quantities of the summary (`derived`): time step, wave speeds, counts, and what the
  // constitutive model reports.
  nlohmann::json derived() const;
  // The whole run with its outputs.
  RunOutcome run(const RunOptions& options);
  // FNV-1a hash of the scenario's inputs in SI: a checkpoint restarts only the same scenario.
  std::uint64_t scenario_hash() const;
  // The state that influences later steps (checkpoints): integrator, soil, bodies, couplings.
  void visit(Archive& archive);

 private:
  struct Run;

  Scenario scenario_;
  // Builds a wheel with its parts and adds them to the system: the wheel, its landing gear (the
  // strut before the contact, which uses the strut force), its contact.
  void add_wheel(const WheelSpec& spec, const SurfaceProfile& surface);
  std::unique_ptr<SoilModel> soil_;
  std::vector<WheelInstance> wheels_;
  std::unique_ptr<SoilSystem> system_;
  std::unique_ptr<Integrator> integrator_;
  // The remaps of an ALE soil (solver.mesh_motion = "ale"); null for a Lagrangian one.
  std::unique_ptr<AleRemapper> ale_;
  double *ale_vx_ = nullptr, *ale_vy_ = nullptr;  // the integrator's half-step velocities of the soil
  std::vector<const SoilContactInterface*> ale_contacts_;  // whose held edges the mesh motion keeps
  // The window that follows the wheel, the integrator's carried velocities of the soil it shifts
  // (null when it carries none), every wheel's contact and the first wheel's x at the start.
  std::unique_ptr<FollowingWindow> window_;
  double *window_vx_ = nullptr, *window_vy_ = nullptr;
  std::vector<SoilContactInterface*> window_contacts_;
  double start_x_ = 0.0;
  void make_following_window();
  void follow_the_wheels();
  int trailing_patch_node() const;  // the rear-most surface node of a contact patch
  void window_moved();              // the domain's ends (domain_end) after shifts or a restart
  double initial_stable_dt_ = 0.0;
  // The first wheel at an end of the domain, with the reason.
  std::optional<std::pair<const WheelInstance*, std::string>> domain_end() const;
  std::optional<std::string> domain_end_reason() const;
  std::string no_step_message(const std::string& reason) const;

  double front_x_ = 0.0;       // x of the front end of the soil surface
  double rear_x_ = 0.0;        // x of the rear end
  int last_surface_node_ = 0;  // index i of the front-most surface node
  long long steps_ = 0;
};

}  // namespace wheelsoil
