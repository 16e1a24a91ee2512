// `wheelsoil plot RUN_DIR [--time T]` (model.md 12): the standard figures (RUN_DIR/figures/*.png) and
// RUN_DIR/report.html of a run, drawn from its own files by scripts/plot_run.py. Sample runs:
//   wheelsoil plot out/reference
//   wheelsoil plot out/b --time 0.03      # contact forces and fields at the snapshot nearest 0.03 s
//   wheelsoil plot out/b --time "30 ms"   # the same: a time with units, as in a scenario
//   wheelsoil plot out/c --exaggeration 20  # deformed grid with displacements x 20
// Exit status: 0 success, 2 RUN_DIR holds no run (summary.json, history.csv), 1 a failure.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "app/figures.hpp"
#include "app/number_options.hpp"
#include "parameters/units.hpp"

namespace wheelsoil::app {
namespace {

// The figure time of --time: a number of seconds or a time with units ("5 ms"), >= 0; nothing,
// with the one-line error on stderr, when it is not one.
std::optional<double> parse_figure_time(const std::string& text) {
  const std::string expected = "expected a time >= 0, in s or with units (e.g. 0.02 or \"20 ms\")";
  try {
    const Quantity q = parse_quantity(text);
    const bool is_time =
        q.dimension == dimensions::time || q.dimension == dimensions::dimensionless;
    if (is_time && std::isfinite(q.value_si) && q.value_si >= 0.0) return q.value_si;
    std::cerr << "wheelsoil: error: --time " << text << ": " << expected << "; found "
              << (is_time ? "a negative time" : dimension_name(q.dimension)) << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "wheelsoil: error: --time " << text << ": " << expected << "; " << e.what()
              << "\n";
  }
  return std::nullopt;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_status) {
  struct PlotOptions {
    std::string directory;
    std::string time;
    double exaggeration = 1.0;
    bool quiet = false;
  };
  auto* cmd = app.add_subcommand(
      "plot", "Draw a run's figures (RUN_DIR/figures/*.png) and write RUN_DIR/report.html");
  auto o = std::make_shared<PlotOptions>();
  cmd->add_option("run_dir", o->directory, "Run directory written by `wheelsoil run`")->required();
  auto* time =
      cmd->add_option("--time", o->time,
                      "Time of the contact-force and field figures, s or with units (\"20 ms\"); "
                      "the nearest snapshot is used (default: output.plot_time, else the "
                      "snapshot after t = 0 nearest the middle of the run)")
          ->type_name("TIME");
  auto* exaggeration =
      cmd->add_option("--exaggeration", o->exaggeration,
                      "Scale of the displacements in the deformed-grid figure (default: automatic)")
          ->check(positive_number());
  cmd->add_flag("-q,--quiet", o->quiet, "Print only warnings and errors");
  cmd->callback([o, time, exaggeration, &exit_status] {
    std::optional<double> t;
    if (time->count() > 0 && !(t = parse_figure_time(o->time))) {
      exit_status = kExitBadInput;
      return;
    }
    const std::optional<double> x =
        exaggeration->count() > 0 ? std::optional<double>(o->exaggeration) : std::nullopt;
    exit_status = make_figures(o->directory, t, o->quiet, x);
  });
}

}  // namespace wheelsoil::app
