#pragma once
// One run of a scenario: builds the mesh, the soil, the integrator (and, when enabled, the
// wheel), advances in time and writes the outputs (SPEC 10, 12).
//
// Phases, in order: build (constructor) -> prepare the run directory -> time loop (history,
// probes, snapshots at their times) -> summary.json. A failure inside the loop stops the run
// with a status "stopped: <reason>" after the outputs written so far are flushed.
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"
#include "wheel/wheel_soil_contact.hpp"

namespace wheelsoil {

struct RunOptions {
  std::filesystem::path directory;  // empty: the scenario's output.directory
  bool overwrite = false;
  bool progress = false;  // a progress line on stderr (a terminal)
  int threads = 0;        // 0: OpenMP default
};

struct RunOutcome {
  std::string status;  // "completed" or "stopped: <reason>"
  std::string end_reason;  // why a completed run ended (end time, max steps, domain end)
  long long steps = 0;
  double end_time = 0.0;
  double wall_seconds = 0.0;
  std::filesystem::path directory;
  bool ok() const { return status == "completed"; }
};

class Simulation {
 public:
  // Throws InputError for a scenario that cannot be run (e.g. a fixed dt above the stability limit).
  explicit Simulation(Scenario scenario);
  ~Simulation();

  const Scenario& scenario() const { return scenario_; }
  SoilModel& soil() { return *soil_; }
  const WheelSoilContact* wheel() const { return wheel_.get(); }
  Integrator& integrator() { return *integrator_; }
  SoilSystem& system() { return *system_; }
  // Derived quantities of the summary (`derived`): time step, wave speeds, counts.
  nlohmann::json derived() const;
  RunOutcome run(const RunOptions& options);

 private:
  Scenario scenario_;
  std::unique_ptr<SoilModel> soil_;
  std::unique_ptr<WheelSoilContact> wheel_;
  std::unique_ptr<SoilSystem> system_;
  std::unique_ptr<Integrator> integrator_;
  double initial_stable_dt_ = 0.0;
};

}  // namespace wheelsoil
