// Runs scripts/plot_run.py (see figures.hpp). The script is started with posix_spawn and an
// argument vector, so that no shell sees (or misreads) the run directory's name.
#include "app/figures.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "app/commands.hpp"

extern char** environ;

namespace wheelsoil::app {

namespace {

constexpr const char* kPython = "/usr/bin/python3";

#ifdef WHEELSOIL_SCRIPTS_DIR
constexpr const char* kScriptsDir = WHEELSOIL_SCRIPTS_DIR;
#else
constexpr const char* kScriptsDir = "scripts";
#endif

}  // namespace

std::filesystem::path scripts_directory() {
  const char* env = std::getenv("WHEELSOIL_SCRIPTS");
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  return std::filesystem::path(kScriptsDir);
}

int make_figures(const std::filesystem::path& run_dir, std::optional<double> time, bool quiet,
                 std::optional<double> exaggeration) {
  const std::filesystem::path script = scripts_directory() / "plot_run.py";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) {
    std::cerr << "wheelsoil: error: " << script.string()
              << " not found (set WHEELSOIL_SCRIPTS to the folder that holds plot_run.py)\n";
    return kExitRunFailed;
  }
  if (!std::filesystem::is_regular_file(kPython, ec)) {
    std::cerr << "wheelsoil: error: " << kPython
              << " not found; the figures need Python 3 with matplotlib and numpy\n";
    return kExitRunFailed;
  }
  std::vector<std::string> args{kPython, script.string(), run_dir.string()};
  if (time) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", *time);
    args.insert(args.end(), {"--time", buffer});
  }
  if (exaggeration) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", *exaggeration);
    args.insert(args.end(), {"--exaggeration", buffer});
  }
  if (quiet) args.emplace_back("--quiet");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::cout.flush();
  std::cerr.flush();
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ);
  if (spawn_error != 0) {
    std::cerr << "wheelsoil: error: cannot start " << kPython << ": " << std::strerror(spawn_error)
              << "\n";
    return kExitRunFailed;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::cerr << "wheelsoil: error: waiting for the plot script: " << std::strerror(errno)
                << "\n";
      return kExitRunFailed;
    }
  }
  if (!WIFEXITED(status)) {
    std::cerr << "wheelsoil: error: the plot script was stopped by signal "
              << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n";
    return kExitRunFailed;
  }
  const int code = WEXITSTATUS(status);
  if (code == kExitSuccess || code == kExitBadInput) return code;
  return kExitRunFailed;  // 1, or anything else the interpreter returns (a Python error, an import
                          // error)
}

}  // namespace wheelsoil::app
