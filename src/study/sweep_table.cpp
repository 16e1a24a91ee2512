#include "study/sweep_table.hpp"

#include <sstream>

#include "output/output_files.hpp"

namespace wheelsoil {

namespace {

// The results of sweep.csv, in order; `per_wheel`: a wheel's result, which with named wheels
// ([[wheels]]) is one column NAME.COLUMN per wheel, from results.wheels.NAME.
struct ResultColumn {
  const char* name;
  bool per_wheel;
};
const ResultColumn kResultColumns[] = {{"mean_drag_ratio", true},
                                       {"peak_drag_ratio_filtered", true},
                                       {"peak_drag_ratio", true},
                                       {"t_peak_drag", true},
                                       {"peak_sinkage_ratio", true},
                                       {"t_peak_sinkage", true},
                                       {"max_contact_nodes", true},
                                       {"energy_balance_error", false},
                                       {"hourglass_energy_ratio", false},
                                       {"hourglass_work_ratio", false},
                                       {"hourglass_stored_ratio", false},
                                       {"peak_hourglass_load_share_filtered", true},
                                       {"steps", false}};

// The names of the named wheels of the study's runs (those of the first run that has them; every
// variant has the same wheels), none for the single [wheel].
std::vector<std::string> wheel_names(const std::vector<SweepVariant>& variants) {
  std::vector<std::string> names;
  for (const SweepVariant& v : variants) {
    if (!v.results.contains("wheels") || !v.results["wheels"].is_object()) continue;
    for (const auto& [name, results] : v.results["wheels"].items()) names.push_back(name);
    break;
  }
  return names;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_value(const nlohmann::json& j) {
  if (j.is_null()) return "";
  if (j.is_string()) return csv_field(j.get<std::string>());
  return csv_field(j.dump());
}

// A result of variant `v`: the column `c` of its results, or of its wheel `wheel`.
nlohmann::json result(const SweepVariant& v, const ResultColumn& c, const std::string* wheel) {
  const nlohmann::json* of = &v.results;
  if (wheel) {
    if (!v.results.contains("wheels") || !v.results["wheels"].contains(*wheel)) return nullptr;
    of = &v.results["wheels"][*wheel];
  }
  return of->is_object() ? of->value(c.name, nlohmann::json()) : nlohmann::json();
}

}  // namespace

std::vector<std::string> sweep_result_columns(const SweepPlan& plan) {
  const std::vector<std::string> wheels = wheel_names(plan.variants);
  std::vector<std::string> names;
  for (const ResultColumn& c : kResultColumns) {
    if (!c.per_wheel || wheels.empty()) names.emplace_back(c.name);
    else
      for (const std::string& w : wheels) names.push_back(w + "." + c.name);
  }
  return names;
}

std::string sweep_csv(const SweepPlan& plan) {
  std::ostringstream csv;
  csv << "variant";
  for (const SweepAxis& a : plan.axes) csv << "," << csv_field(a.key) << "," << csv_field(a.key + "_si");
  for (const std::string& name : sweep_result_columns(plan)) csv << "," << csv_field(name);
  csv << ",status\n";
  const std::vector<std::string> wheels = wheel_names(plan.variants);
  for (const SweepVariant& v : plan.variants) {
    csv << csv_field(v.name);
    for (std::size_t a = 0; a < plan.axes.size(); ++a)
      csv << "," << csv_field(v.values[a]) << "," << csv_value(a < v.si.size() ? v.si[a] : nlohmann::json());
    for (const ResultColumn& c : kResultColumns) {
      if (!c.per_wheel || wheels.empty()) {
        csv << "," << csv_value(result(v, c, nullptr));
        continue;
      }
      for (const std::string& w : wheels) csv << "," << csv_value(result(v, c, &w));
    }
    csv << "," << csv_field(v.status) << "\n";
  }
  return csv.str();
}

nlohmann::json sweep_json(const SweepPlan& plan) {
  nlohmann::json rows = nlohmann::json::array();
  int completed = 0;
  for (const SweepVariant& v : plan.variants) {
    nlohmann::json given = nlohmann::json::object(), si = nlohmann::json::object();
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      given[plan.axes[a].key] = v.values[a];
      si[plan.axes[a].key] = a < v.si.size() ? v.si[a] : nlohmann::json();
    }
    completed += v.ok() ? 1 : 0;
    rows.push_back({{"name", v.name},
                    {"directory", v.name},
                    {"values", given},
                    {"values_si", si},
                    {"overrides", v.overrides},
                    {"exit_status", v.exit_status},
                    {"status", v.status},
                    {"wall_seconds", v.wall_seconds},
                    {"warnings", v.warnings},
                    {"results", v.results}});
  }
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : plan.axes)
    axes.push_back({{"key", a.key}, {"values", a.values}, {"unit", a.unit ? nlohmann::json(*a.unit) : nlohmann::json()}});
  return {{"scenario", plan.scenario_file ? plan.scenario_file->string() : std::string("(reference landing)")},
          {"axes", axes},
          {"overrides", plan.plain},
          {"variants", rows},
          {"completed", completed},
          {"failed", int(plan.variants.size()) - completed}};
}

void write_sweep_tables(const SweepPlan& plan, const std::filesystem::path& directory) {
  write_file_atomically(directory / "sweep.csv", sweep_csv(plan));
  write_file_atomically(directory / "sweep.json", sweep_json(plan).dump(2) + "\n");
}

}  // namespace wheelsoil
