#include "study/sweep_plan.hpp"

#include <cctype>
#include <fstream>
#include <map>
#include <set>

#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "wheelsoil/version.hpp"

namespace wheelsoil {

namespace fs = std::filesystem;

std::vector<std::string> split_top_level(const std::string& value) {
  std::vector<std::string> parts;
  std::string current;
  int depth = 0;
  char quote = 0;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const char c = value[k];
    if (quote) {
      current += c;
      if (quote == '"' && c == '\\' && k + 1 < value.size())
        current += value[++k];
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '"' || c == '\'')
      quote = c;
    else if (c == '[' || c == '{')
      ++depth;
    else if (c == ']' || c == '}')
      --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  for (auto& p : parts) {
    const std::size_t a = p.find_first_not_of(" \t"), b = p.find_last_not_of(" \t");
    p = a == std::string::npos ? std::string() : p.substr(a, b - a + 1);
  }
  return parts;
}

namespace {

// A directory name from "key=value": quotes dropped, anything but [A-Za-z0-9.=+-] becomes '_'.
std::string sanitise(const std::string& key, std::string value) {
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
    value = value.substr(1, value.size() - 2);
  std::string out;
  for (char c : key + "=" + value) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' || c == '+' || c == '-';
    const char d = keep ? c : '_';
    if (d == '_' && (out.empty() || out.back() == '_' || out.back() == '=')) continue;
    out += d;
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

// The value at a dotted key of the `inputs` echo (null when absent).
nlohmann::json echoed(const nlohmann::json& inputs, const std::string& key) {
  const nlohmann::json* j = &inputs;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!j->is_object() || !j->contains(part)) return nullptr;
    j = &(*j)[part];
    if (dot == std::string::npos) return *j;
    start = dot + 1;
  }
}

}  // namespace

SweepPlan make_plan(const std::optional<fs::path>& file, std::vector<SweepAxis> axes, std::vector<std::string> plain) {
  if (axes.empty())
    throw InputError(
        "no sweep axis: give at least one key with two or more values (for a single run use `wheelsoil run`)");
  std::set<std::string> keys;
  for (const std::string& p : plain) keys.insert(p.substr(0, p.find('=')));
  for (const SweepAxis& a : axes) {
    if (a.key.empty() || a.key.find('=') != std::string::npos)
      throw InputError("sweep axis '" + a.key + "': expected a dotted key such as wheel.radius");
    if (a.values.empty()) throw InputError("sweep axis " + a.key + ": no values");
    for (const std::string& v : a.values)
      if (v.empty()) throw InputError("sweep axis " + a.key + ": an empty value in its list");
    if (!keys.insert(a.key).second) throw InputError("the key '" + a.key + "' is set twice");
  }
  SweepPlan plan;
  plan.scenario_file = file;
  plan.plain = std::move(plain);
  plan.variants.resize(1);
  for (const SweepAxis& axis : axes) {
    std::vector<SweepVariant> next;
    for (const SweepVariant& v : plan.variants)
      for (const std::string& value : axis.values) {
        SweepVariant w = v;
        w.values.push_back(value);
        w.name += (w.name.empty() ? "" : ",") + sanitise(axis.key, value);
        next.push_back(std::move(w));
      }
    plan.variants = std::move(next);
  }
  std::map<std::string, int> seen;
  for (SweepVariant& v : plan.variants) {
    if (const int n = ++seen[v.name]; n > 1) v.name += "-" + std::to_string(n);  // "20 in" and "20_in"
    v.overrides = plan.plain;
    for (std::size_t a = 0; a < axes.size(); ++a) v.overrides.push_back(axes[a].key + "=" + v.values[a]);
  }
  plan.axes = std::move(axes);
  return plan;
}

SweepPlan plan_from_sets(const std::optional<fs::path>& file, const std::vector<std::string>& sets) {
  std::vector<std::string> plain;
  std::vector<SweepAxis> axes;
  std::set<std::string> keys;
  for (const std::string& s : sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + s + ": expected KEY=VALUE or KEY=V1,V2,... with a dotted key such as wheel.radius");
    const std::string key = s.substr(0, eq);
    if (!keys.insert(key).second) throw InputError("--set " + s + ": the key '" + key + "' is set twice");
    const std::vector<std::string> values = split_top_level(s.substr(eq + 1));
    if (values.size() == 1) {
      plain.push_back(s);
      continue;
    }
    for (const auto& v : values)
      if (v.empty()) throw InputError("--set " + s + ": an empty value in the list of '" + key + "'");
    axes.push_back({key, values, std::nullopt});
  }
  if (axes.empty())
    throw InputError(
        "no sweep axis: give at least one --set KEY=V1,V2,... with two or more values "
        "(for a single run use `wheelsoil run`)");
  return make_plan(file, std::move(axes), std::move(plain));
}

void validate_plan(SweepPlan& plan) {
  plan.figures = false;
  for (SweepVariant& v : plan.variants) {
    try {
      Scenario s = load_scenario(plan.scenario_file, v.overrides);
      plan.figures = plan.figures || s.output.figures;
      v.si.clear();
      for (SweepAxis& a : plan.axes) {
        v.si.push_back(echoed(s.inputs, a.key));
        if (const auto unit = s.input_units.find(a.key); unit != s.input_units.end())
          a.unit = unit->second;
        else if (v.si.back().is_number())
          a.unit = "";
      }
      v.inputs = s.inputs;
      const Simulation check(std::move(s));
    } catch (const InputError& e) {
      throw InputError("variant " + v.name + ": " + e.what());
    }
  }
}

bool holds_run(const fs::path& dir) {
  for (const char* marker : {"summary.json", "history.csv", "probes.csv", "contacts.csv"})
    if (fs::exists(dir / marker)) return true;
  return false;
}

void check_study_directory(const SweepPlan& plan, const fs::path& directory, bool overwrite, bool resume) {
  if (fs::exists(directory) && !fs::is_directory(directory))
    throw InputError(directory.string() + " exists and is not a directory");
  if (overwrite || resume) return;
  if (fs::exists(directory / "sweep.csv") || fs::exists(directory / "sweep.json"))
    throw InputError(directory.string() +
                     " holds a previous sweep (sweep.csv); choose another directory, continue it (--resume, "
                     "resume=True) or replace it (--overwrite, overwrite=True)");
  for (const SweepVariant& v : plan.variants)
    if (holds_run(directory / v.name))
      throw InputError((directory / v.name).string() +
                       " holds a previous run; choose another directory, or pass --overwrite (overwrite=True)");
}

namespace {

std::optional<nlohmann::json> read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace

bool holds_completed_run(const fs::path& dir, const SweepVariant& variant) {
  const std::optional<nlohmann::json> summary = read_json(dir / "summary.json");
  if (!summary || !summary->is_object()) return false;
  const nlohmann::json program = summary->value("program", nlohmann::json::object());
  const nlohmann::json run = summary->value("run", nlohmann::json::object());
  return program.value("version", std::string()) == kVersion && run.value("status", std::string()) == "completed" &&
         summary->value("inputs", nlohmann::json()) == variant.inputs;
}

void read_variant_outcome(SweepVariant& v, const fs::path& dir, int exit_status, const std::string& failure) {
  v.exit_status = exit_status;
  v.status = failure.empty() ? "failed: exit status " + std::to_string(exit_status) : failure;
  v.warnings.clear();
  const std::optional<nlohmann::json> summary = read_json(dir / "summary.json");
  if (!summary) {
    v.status += " without a readable summary.json (see " + (dir / "run.log").string() + ")";
    return;
  }
  v.results = summary->value("results", nlohmann::json::object());
  if (summary->contains("run")) {
    const nlohmann::json& run = (*summary)["run"];
    v.status = run.value("status", v.status);
    v.wall_seconds = run.value("wall_seconds", 0.0);
    // The run's own warnings: those of its results and of its scenario.
    for (const nlohmann::json& w : run.value("warnings", nlohmann::json::array()))
      if (w.is_string()) v.warnings.push_back(w.get<std::string>());
  }
}

}  // namespace wheelsoil
