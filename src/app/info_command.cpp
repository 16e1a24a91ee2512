// `wheelsoil info` (docs/model.md 12): a scenario's inputs and derived quantities with their units,
// and an estimate of the run's steps and wall time from a few steps timed on this machine; or
// the registered models, laws and boundary types.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/scenario_options.hpp"
#include "run/simulation.hpp"
#include "run/thread_count.hpp"
#include "scenario/input_error.hpp"
#include "scenario/quantity_text.hpp"
#include "scenario/registry_docs.hpp"

namespace wheelsoil::app {

namespace {

// The units of `derived` (Simulation::derived), by key; a key not listed is a count or a ratio.
const std::map<std::string, std::string>& derived_units() {
  static const std::map<std::string, std::string> units{
      {"dt", "s"},           {"stable_dt", "s"},       {"c_d", "m/s"},     {"c_s", "m/s"},
      {"soil_mass_per_width", "kg/m"}, {"relaxation_time", "s"}, {"relaxed_modulus", "Pa"},
      {"apex_stress", "Pa"}};
  return units;
}

std::string value_text(const nlohmann::json& v, const std::string& unit) {
  if (v.is_number_float()) return readable_with_unit(v.get<double>(), unit);
  if (v.is_array()) {
    std::string out = "[";
    for (const nlohmann::json& e : v) out += (out.size() > 1 ? ", " : "") + value_text(e, unit);
    return out + "]";
  }
  return v.dump();
}

// One "  key  value unit" line per leaf of `j`, keys dotted from `prefix`.
void print_leaves(const nlohmann::json& j, const std::string& prefix,
                  const std::map<std::string, std::string>& units) {
  for (const auto& [key, v] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (v.is_object()) {
      print_leaves(v, name, units);
      continue;
    }
    const auto u = units.find(name);
    std::printf("  %-36s %s\n", name.c_str(), value_text(v, u == units.end() ? "" : u->second).c_str());
  }
}

// Steps and wall time of the whole run, from the first steps of `sim` timed here: at least 20
// steps or 0.2 s of wall time, at most 5 s; a run that ends within them is timed whole. The steps
// left follow the mean time step so far; the step shrinks as the soil deforms and the outputs and
// figures add their part, so the estimate is a lower bound of the order.
void print_estimate(Simulation& sim, double end_time) {
  const int threads = default_thread_count(sim.soil().element_count(), kAvailableThreads);
  omp_set_num_threads(threads);
  const double dt = sim.derived()["dt"].get<double>();
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  long long timed = 0;
  double seconds = 0.0;
  while (!sim.stop_reason() && seconds < 5.0 && (timed < 20 || seconds < 0.2)) {
    sim.step();
    ++timed;
    seconds = std::chrono::duration<double>(clock::now() - start).count();
  }
  const bool whole = sim.stop_reason().has_value();
  const double steps = whole ? double(timed) : timed > 0 ? std::ceil(double(timed) * end_time / sim.time())
                                                         : std::ceil(end_time / dt);
  std::printf("estimate:\n  %-36s %.0f (%s)\n", "steps", steps,
              whole ? "the whole run, timed here" : "solver.end_time over the mean time step of the steps timed");
  if (timed == 0) return;
  const double per_step = seconds / double(timed);
  std::printf("  %-36s %s on %d thread%s (%lld steps timed here, %s element-updates/s), outputs and figures not "
              "counted\n",
              "run time", readable_with_unit(per_step * steps, "s").c_str(), threads, threads == 1 ? "" : "s", timed,
              readable_number(double(sim.soil().element_count()) / per_step).c_str());
}

void print_info(Simulation& sim, const Scenario& s) {
  std::printf("%s\n", s.title.c_str());
  std::printf("inputs (SI):\n");
  print_leaves(s.inputs, "", s.input_units);
  std::printf("derived:\n");
  print_leaves(sim.derived(), "", derived_units());
  print_estimate(sim, s.solver.end_time);
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_status) {
  auto* cmd = app.add_subcommand(
      "info",
      "The scenario's inputs in SI with their units, its derived quantities and an estimate of the "
      "run's steps and time; no run. With --models or --keys-markdown: the registered models, "
      "friction laws and boundary types");
  auto scenario = std::make_shared<ScenarioOptions>();
  auto models = std::make_shared<bool>(false);
  auto keys_markdown = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  add_scenario_options(*cmd, *scenario);
  cmd->add_flag("--models", *models,
                "List the registered constitutive models, friction laws and boundary types with their keys");
  cmd->add_flag("--keys-markdown", *keys_markdown,
                "Print the key tables of the registered models, laws and boundary types as Markdown "
                "(the generated blocks of docs/scenario.md)");
  cmd->add_flag("--json", *json,
                "Print the inputs (SI), their units and the derived quantities as JSON, with no estimate");
  cmd->callback([=, &exit_status] {
    if (*models || *keys_markdown) {
      std::cout << (*models ? registry_listing() : "") << (*keys_markdown ? registry_markdown() : "");
      exit_status = kExitSuccess;
      return;
    }
    try {
      Scenario s = load_scenario(scenario->path(), scenario->overrides);
      print_warnings(s);
      Simulation sim(std::move(s));
      const Scenario& read = sim.scenario();
      if (*json) {
        const nlohmann::json info{{"inputs", read.inputs}, {"units", read.input_units}, {"derived", sim.derived()}};
        std::cout << info.dump(2) << "\n";
      } else {
        print_info(sim, read);
      }
      exit_status = kExitSuccess;
    } catch (const InputError& e) {
      std::cerr << "wheelsoil: error: " << e.what() << "\n";
      exit_status = kExitBadInput;
    }
  });
}

}  // namespace wheelsoil::app
