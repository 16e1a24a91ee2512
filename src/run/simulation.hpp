#pragma once
// One run of a scenario: builds the mesh, the soil, the integrator (and, when enabled, the
// wheel), advances in time and writes the outputs (SPEC 10, 12).
//
// Phases, in order: build (constructor) -> prepare the run directory -> time loop (history,
// probes, snapshots at their times) -> summary.json. A failure inside the loop stops the run
// with a status "stopped: <reason>" after the outputs written so far are flushed.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"
#include "wheel/wheel_soil_contact.hpp"

namespace wheelsoil {
// What a checkpoint says about itself (read before the scenario is loaded, for a restart).
struct CheckpointInfo {
  std::string version;
  std::uint64_t scenario_hash = 0;
  std::optional<std::filesystem::path> scenario_file;
  std::vector<std::string> overrides;
  long long step = 0;
  double time = 0.0;
};
// Reads DIR/checkpoint.bin's header. Throws CheckpointError when there is none or it is damaged.
CheckpointInfo read_checkpoint_info(const std::filesystem::path& run_directory);
}  // namespace wheelsoil

namespace wheelsoil {

struct RunOptions {
  std::filesystem::path directory;  // empty: the scenario's output.directory
  bool overwrite = false;
  bool progress = false;  // a progress line on stderr (a terminal)
  int threads = 0;        // 0: OpenMP default
  std::optional<double> checkpoint_every;  // simulated seconds between checkpoints
  bool restart = false;   // continue from directory/checkpoint.bin
  bool handle_signals = true;  // stop cleanly on SIGINT and SIGTERM
};

struct RunOutcome {
  std::string status;  // "completed", "stopped: <reason>" or "interrupted"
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
  // FNV-1a hash of the scenario's inputs in SI: a checkpoint restarts only the same scenario.
  std::uint64_t scenario_hash() const;

 private:
  struct LoopState;
  void save_checkpoint(const std::filesystem::path& dir, const LoopState& st);
  void load_checkpoint(const std::filesystem::path& dir, LoopState& st);

  Scenario scenario_;
  std::unique_ptr<SoilModel> soil_;
  std::unique_ptr<WheelSoilContact> wheel_;
  std::unique_ptr<SoilSystem> system_;
  std::unique_ptr<Integrator> integrator_;
  double initial_stable_dt_ = 0.0;
};

}  // namespace wheelsoil
