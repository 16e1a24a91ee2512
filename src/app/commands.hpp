#pragma once
// Sub-commands of the `wheelsoil` program (model.md 12). Each file src/app/<name>_command.cpp
// registers one sub-command on the CLI11 application; its callback stores the process exit
// status in `exit_status`: 0 success, 2 bad input, 1 a run that failed (model.md 12).
#include <CLI/CLI.hpp>

namespace wheelsoil::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

void add_run_command(CLI::App& app, int& exit_status);
void add_info_command(CLI::App& app, int& exit_status);
void add_grid_command(CLI::App& app, int& exit_status);
void add_plot_command(CLI::App& app, int& exit_status);
void add_sweep_command(CLI::App& app, int& exit_status);

}  // namespace wheelsoil::app
