#pragma once
// The standard figures and report of a run (model.md 8, 10): runs scripts/plot_run.py with
// /usr/bin/python3 on a run directory, which writes RUN_DIR/figures/*.png and RUN_DIR/report.html
// from the run's own files (the script is found and run by app/script_launcher.hpp). Used by
// `wheelsoil plot` and at the end of `wheelsoil run` when output.figures is true.
#include <filesystem>
#include <optional>

namespace wheelsoil::app {

// Draws the figures of the run in `run_dir`; `time` is the time of the contact-force and field
// figures (the script's default, 0.02 s, when empty); `quiet` leaves only warnings and errors on
// the terminal; `exaggeration` scales the displacements of the deformed-grid figure (automatic when
// empty). Returns the script's exit status: 0 success, 2 `run_dir` is not a run directory
// (no summary.json or history.csv), 1 any other failure (no python3, no script, a figure failed).
int make_figures(const std::filesystem::path& run_dir, std::optional<double> time, bool quiet,
                 std::optional<double> exaggeration = std::nullopt);

}  // namespace wheelsoil::app
