// Runs scripts/plot_run.py (see figures.hpp) through the script launcher.
#include "app/figures.hpp"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/script_launcher.hpp"

namespace wheelsoil::app {

namespace {

// A time or scale as the script reads it back exactly.
std::string exact_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace

int make_figures(const std::filesystem::path& run_dir, std::optional<double> time, bool quiet,
                 std::optional<double> exaggeration) {
  std::vector<std::string> arguments{run_dir.string()};
  if (time) arguments.insert(arguments.end(), {"--time", exact_number(*time)});
  if (exaggeration)
    arguments.insert(arguments.end(), {"--exaggeration", exact_number(*exaggeration)});
  if (quiet) arguments.emplace_back("--quiet");
  const ScriptRun run = run_script("plot_run.py", arguments);
  if (!run.exited()) {
    std::cerr << "wheelsoil: error: " << run.problem << "\n";
    return kExitRunFailed;
  }
  if (run.exit_status == kExitSuccess || run.exit_status == kExitBadInput) return run.exit_status;
  return kExitRunFailed;  // 1, or anything else the interpreter returns (a Python error, an import
                          // error)
}

}  // namespace wheelsoil::app
