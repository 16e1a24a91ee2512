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
};

struct SummaryParts {
  std::string title;
  nlohmann::json inputs;
  nlohmann::json derived;
  nlohmann::json peaks;       // results tracked over the history (peak drag ratio, ...)
  nlohmann::json contact;     // results of the contact (unsettled steps, projection work); may be null
  const HistoryRecord* last = nullptr;  // the last history row
  double initial_kinetic = 0.0;         // kinetic energy before the first step, J/m
  RunReport run;
};

nlohmann::json make_summary(const SummaryParts& parts);
void write_summary(const std::filesystem::path& run_directory, const nlohmann::json& summary);

}  // namespace wheelsoil
