#pragma once
// The plot scripts of scripts/ (plot_run.py, plot_grid.py, plot_sweep.py): where they are found
// and how they are run. A script is run by /usr/bin/python3, started with posix_spawn and an
// argument vector: no shell sees the arguments, so a directory name needs no quoting and cannot
// be misread.
#include <filesystem>
#include <string>
#include <vector>

namespace wheelsoil::app {

// The interpreter of the scripts; they need matplotlib and numpy.
inline constexpr const char* kPython = "/usr/bin/python3";

// The folder that holds the scripts: $WHEELSOIL_SCRIPTS when set and not empty, else an installed
// program's share/wheelsoil/scripts beside its bin/, else the source tree's scripts/ folder
// (compile definition WHEELSOIL_SCRIPTS_DIR).
std::filesystem::path scripts_directory();

// What the script may print: everything, or only its warnings and errors (standard error).
enum class ScriptOutput { shown, errors_only };

struct ScriptRun {
  // The script's exit status when it ran to its end (a Python error, e.g. no matplotlib, is 1);
  // -1 when it could not be started or was stopped by a signal.
  int exit_status = -1;
  // Why the script did not run to its end, naming the script or the interpreter, e.g.
  // "/src/scripts/plot_grid.py not found (set WHEELSOIL_SCRIPTS to the folder that holds
  // plot_grid.py)"; "" when it exited, whatever its status.
  std::string problem;

  bool exited() const { return problem.empty(); }
  bool succeeded() const { return exited() && exit_status == 0; }
};

// Runs `kPython scripts_directory()/script_name arguments...` and waits for it. Flushes
// std::cout and std::cerr first, so that the script's lines come after the program's.
ScriptRun run_script(const std::string& script_name, const std::vector<std::string>& arguments,
                     ScriptOutput output = ScriptOutput::shown);

// Runs `kPython arguments...` (e.g. -m wheelsoil sweep ...) with this program's Python module first
// on its path (an installed program's under its prefix, compile definition
// WHEELSOIL_PYTHON_INSTALL_DIR; else the build tree's, WHEELSOIL_PYTHON_DIR) and waits for it, ignoring SIGINT and SIGTERM meanwhile: they reach
// the module, which stops cleanly.
ScriptRun run_python_module(const std::vector<std::string>& arguments);

}  // namespace wheelsoil::app
