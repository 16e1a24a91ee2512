#pragma once
// summary.json (docs/model.md 12): program, title, the inputs in SI, the derived quantities, the
// results of the run and how it ran. Written atomically at the end of every run, also a stopped
// or interrupted one.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/history_record.hpp"

namespace wheelsoil {

struct RunReport {
  std::string status;      // "completed", "stopped: <reason>" or "interrupted"
  std::string end_reason;  // why it ended
  long long steps = 0;
  double end_time = 0.0;
  double wall_seconds = 0.0;
  int threads = 1;
  double element_updates_per_second = 0.0;
  nlohmann::json warnings = nlohmann::json::array();
  std::string directory;  // the run directory the outputs were written to, absolute
  std::string mesh_quality = "good";  // or "degraded" (model.md 2.9)
};

struct SummaryParts {
  std::string title;
  nlohmann::json inputs;
  nlohmann::json derived;
  nlohmann::json peaks;       // results tracked over the history (peak drag ratio, ...), the wheels' included
  // The wheels are named ([[wheels]]): their results, `final` included, are in peaks["wheels"], and
  // results.final holds the time alone.
  bool named_wheels = false;
  const HistoryRecord* last = nullptr;  // the last history row
  double initial_kinetic = 0.0;         // kinetic energy before the first step, J/m
  double max_strain_energy = 0.0;       // largest strain_energy of the history, J/m
  double max_stored_elastic_energy = 0.0;  // largest stored_elastic_energy of the history, J/m
  RunReport run;
};

// Hour-glass energy ratio above which a run is warned about (the usual practice of explicit FE
// codes: hour-glass energy below 10 % of the internal energy).
inline constexpr double kHourglassEnergyLimit = 0.10;

// results.hourglass_energy_ratio: energy_hourglass of the last row over the largest strain energy
// (0 when neither has any; infinity for hour-glass energy without strain energy).
double hourglass_energy_ratio(const HistoryRecord& last, double max_strain_energy);
// The warning of a run whose ratio exceeds kHourglassEnergyLimit, or "" when it does not.
std::string hourglass_warning(double ratio, const nlohmann::json& inputs);

// A wheel's state in the last history row (`final`: x_w, y_w, vx_w, vy_w, omega, sinkage_ratio,
// drag_ratio), of the columns with `prefix` (its instance's).
void add_final_wheel_state(const HistoryRecord& row, const std::string& prefix, nlohmann::json& state);
nlohmann::json make_summary(const SummaryParts& parts);
void write_summary(const std::filesystem::path& run_directory, const nlohmann::json& summary);

}  // namespace wheelsoil
