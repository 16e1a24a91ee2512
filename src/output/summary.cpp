#include "output/summary.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "output/output_files.hpp"
#include "wheelsoil/version.hpp"

namespace wheelsoil {

double hourglass_energy_ratio(const HistoryRecord& last, double max_strain_energy) {
  const double hourglass = last.value("energy_hourglass");
  if (max_strain_energy > 0.0) return hourglass / max_strain_energy;
  return hourglass > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

std::string hourglass_warning(double ratio, const nlohmann::json& inputs) {
  if (!(ratio > kHourglassEnergyLimit)) return "";
  std::string method = "?";
  if (inputs.contains("solver") && inputs["solver"].contains("hourglass"))
    method = inputs["solver"]["hourglass"].get<std::string>();
  const char* remedy = method == "flanagan-belytschko"
                           ? "use a finer mesh"
                           : "use solver.hourglass = \"flanagan-belytschko\" or a finer mesh";
  char text[400];
  std::snprintf(text, sizeof text,
                "hour-glass energy is %.3g of the largest strain energy (solver.hourglass = \"%s\"), "
                "above the %.2g that explicit FE practice accepts: the results carry a spurious "
                "deformation mode; %s (docs/reference-landing.md)",
                ratio, method.c_str(), kHourglassEnergyLimit, remedy);
  return text;
}

void add_final_wheel_state(const HistoryRecord& row, const std::string& prefix, nlohmann::json& state) {
  for (const char* name : {"x_w", "y_w", "vx_w", "vy_w", "omega", "sinkage_ratio", "drag_ratio"})
    state[name] = row.value(prefix, name);
}

nlohmann::json make_summary(const SummaryParts& p) {
  nlohmann::json summary;
  summary["program"] = {{"name", "wheelsoil"}, {"version", kVersion}};
  summary["title"] = p.title;
  summary["inputs"] = p.inputs;
  summary["derived"] = p.derived;
  nlohmann::json res = p.peaks;
  res["steps"] = p.run.steps;
  res["end_time"] = p.run.end_time;
  res["end_reason"] = p.run.end_reason;
  // KE(0) of the balance, before the first step: history.csv's kinetic energies are those after
  // the update that follows each row (model.md 2.8), so its first row's is not KE(0).
  res["initial_kinetic_energy"] = p.initial_kinetic;
  const HistoryRecord& row = *p.last;
  const double supplied = row.total(ColumnRole::external_work) + p.initial_kinetic;
  res["energy_balance_error"] =
      supplied != 0.0 ? std::abs(row.energy_residual(p.initial_kinetic)) / std::abs(supplied) : 0.0;
  nlohmann::json final_state = {{"time", row.time()}};
  if (!p.named_wheels) add_final_wheel_state(row, "", final_state);
  res["final"] = final_state;
  const double ratio = hourglass_energy_ratio(row, p.max_strain_energy);
  res["hourglass_energy_ratio"] = std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json(nullptr);
  // The hour-glass energy over the energy supplied (external work and KE(0)): a ratio that has no
  // small denominator near touch-down (model.md 2.7).
  const double hourglass = row.has("energy_hourglass") ? row.value("energy_hourglass") : 0.0;
  res["hourglass_work_ratio"] = supplied != 0.0 ? nlohmann::json(hourglass / std::abs(supplied)) : nlohmann::json(nullptr);
  // What the stiffness form's springs hold at the end over the work of its forces: 1 when they
  // hold what was put in, to the lag of the measurement (model.md 2.7.2); only with that form.
  if (row.has("hourglass_spring_energy"))
    res["hourglass_stored_fraction"] =
        hourglass > 0.0 ? nlohmann::json(row.value("hourglass_spring_energy") / hourglass) : nlohmann::json(nullptr);
  res["max_strain_energy"] = p.max_strain_energy;
  // The hour-glass energy over the largest recoverable elastic energy of the run (model.md 3.6):
  // on a plastic or viscous soil the stress work also holds what was dissipated, so this ratio is
  // the stricter one.
  res["max_stored_elastic_energy"] = p.max_stored_elastic_energy;
  res["hourglass_stored_ratio"] =
      p.max_stored_elastic_energy > 0.0 ? nlohmann::json(hourglass / p.max_stored_elastic_energy) : nlohmann::json(nullptr);
  summary["results"] = res;
  summary["run"] = {{"wall_seconds", p.run.wall_seconds},
                    {"threads", p.run.threads},
                    {"element_updates_per_second", p.run.element_updates_per_second},
                    {"status", p.run.status},
                    {"mesh_quality", p.run.mesh_quality},
                    {"directory", p.run.directory},
                    {"warnings", p.run.warnings}};
  return summary;
}

void write_summary(const std::filesystem::path& run_directory, const nlohmann::json& summary) {
  write_file_atomically(run_directory / "summary.json", summary.dump(2) + "\n");
}

}  // namespace wheelsoil
