// `wheelsoil plot RUN_DIR [--time T]` (model.md 12): the standard figures (RUN_DIR/figures/*.png) and
// RUN_DIR/report.html of a run, drawn from its own files by scripts/plot_run.py. Sample runs:
//   wheelsoil plot out/reference
//   wheelsoil plot out/b --time 0.03      # contact forces and fields at the snapshot nearest 0.03
//   wheelsoil plot out/c --exaggeration 20  # deformed grid with displacements x 20
// Exit status: 0 success, 2 RUN_DIR holds no run (summary.json, history.csv), 1 a failure.
#include <memory>
#include <optional>
#include <string>

#include "app/commands.hpp"
#include "app/figures.hpp"
#include "app/number_options.hpp"

namespace wheelsoil::app {

void add_plot_command(CLI::App& app, int& exit_status) {
  struct PlotOptions {
    std::string directory;
    double time = 0.02;
    double exaggeration = 1.0;
    bool quiet = false;
  };
  auto* cmd = app.add_subcommand(
      "plot", "Draw a run's figures (RUN_DIR/figures/*.png) and write RUN_DIR/report.html");
  auto o = std::make_shared<PlotOptions>();
  cmd->add_option("run_dir", o->directory, "Run directory written by `wheelsoil run`")->required();
  auto* time = cmd->add_option("--time", o->time,
                               "Time of the contact-force and field figures, s (default 0.02; the "
                               "nearest snapshot is used)");
  auto* exaggeration =
      cmd->add_option("--exaggeration", o->exaggeration,
                      "Scale of the displacements in the deformed-grid figure (default: automatic)")
          ->check(positive_number());
  cmd->add_flag("-q,--quiet", o->quiet, "Print only warnings and errors");
  cmd->callback([o, time, exaggeration, &exit_status] {
    const std::optional<double> t =
        time->count() > 0 ? std::optional<double>(o->time) : std::nullopt;
    const std::optional<double> x =
        exaggeration->count() > 0 ? std::optional<double>(o->exaggeration) : std::nullopt;
    exit_status = make_figures(o->directory, t, o->quiet, x);
  });
}

}  // namespace wheelsoil::app
