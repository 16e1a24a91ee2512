#pragma once
// The scenario arguments that `run` and `info` share: the scenario file and its --set overrides.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenario/scenario.hpp"

namespace wheelsoil::app {

struct ScenarioOptions {
  std::string file;
  std::vector<std::string> overrides;
  std::optional<std::filesystem::path> path() const {
    return file.empty() ? std::nullopt : std::optional<std::filesystem::path>(file);
  }
};

inline void add_scenario_options(CLI::App& cmd, ScenarioOptions& o) {
  cmd.add_option("scenario", o.file, "Scenario file (TOML); none: the reference landing on soil A")
      ->check(CLI::ExistingFile);
  cmd.add_option("--set", o.overrides, "Override a scenario key, e.g. --set wheel.radius=0.8 (repeatable)")
      ->type_name("KEY=VALUE");
}

inline void print_warnings(const Scenario& s) {
  for (const auto& w : s.warnings) std::cerr << "wheelsoil: warning: " << w << "\n";
}

}  // namespace wheelsoil::app
