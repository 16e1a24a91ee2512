// `wheelsoil run` (docs/model.md 12).
#include <unistd.h>

#include <iostream>
#include <optional>

#include "app/commands.hpp"
#include "app/figures.hpp"
#include "app/number_options.hpp"
#include "app/scenario_options.hpp"
#include "output/output_files.hpp"
#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "parameters/units.hpp"

namespace wheelsoil::app {

namespace {

// --checkpoint-every: a positive time, seconds or with a time unit.
double checkpoint_interval(const std::string& text) {
  Quantity q{};
  try {
    q = parse_quantity(text);
  } catch (const std::invalid_argument& e) {
    throw InputError("--checkpoint-every " + text + ": expected a time; " + e.what());
  }
  if (!(q.dimension == dimensions::time || q.dimension == dimensions::dimensionless) ||
      !(q.value_si > 0.0))
    throw InputError("--checkpoint-every " + text +
                     ": expected a positive time, e.g. 0.01 or \"10 ms\"");
  return q.value_si;
}

void say_already_completed(const std::filesystem::path& directory) {
  std::cout << "wheelsoil: the run in " << directory.string()
            << " is complete (summary.json: run.status = \"completed\"); nothing to continue, nothing written. "
               "To compute it again from the start: wheelsoil run ... -o "
            << directory.string() << " --overwrite\n";
}

// What a finished run prints: its outcome and warnings, how to continue an interrupted one, and
// the figures of one that was not interrupted (an interrupted run stops now: its figures are
// left to `wheelsoil plot`). Figures are drawn from the files just written; their failure does
// not fail the run.
void report_outcome(const RunOutcome& r, bool figures, bool quiet) {
  if (!quiet)
    std::cout << "wheelsoil: " << r.status << " (" << r.end_reason << "): " << r.steps << " steps to t = " << r.end_time
              << " s in " << r.wall_seconds << " s; outputs in " << r.directory.string() << "\n";
  for (const auto& w : r.warnings) std::cerr << "wheelsoil: warning: " << w << "\n";
  if (!r.ok()) std::cerr << "wheelsoil: run " << r.status << "\n";
  if (r.status == "interrupted") {
    std::cerr << "wheelsoil: continue it with: wheelsoil run --restart " << r.directory.string() << "\n";
    if (figures)
      std::cerr << "wheelsoil: figures not drawn; draw them from what was written with: wheelsoil plot "
                << r.directory.string() << "\n";
    return;
  }
  if (figures && make_figures(r.directory, std::nullopt, quiet) != kExitSuccess)
    std::cerr << "wheelsoil: warning: the figures of " << r.directory.string()
              << " were not all made (see above); the run's other outputs are complete\n";
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_status) {
  auto* cmd = app.add_subcommand("run", "Run a scenario and write its outputs (history, fields, summary, figures)");
  auto scenario = std::make_shared<ScenarioOptions>();
  auto directory = std::make_shared<std::string>();
  auto overwrite = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto threads = std::make_shared<int>(0);
  auto checkpoint_every = std::make_shared<std::string>();
  auto restart = std::make_shared<std::string>();
  add_scenario_options(*cmd, *scenario);
  cmd->add_option("--checkpoint-every", *checkpoint_every,
                  "Write DIR/checkpoint.bin every this much simulated time (seconds, or with a unit: \"5 ms\")")
      ->type_name("TIME");
  cmd->add_option("--restart", *restart,
                  "Continue the run in DIR from its checkpoint (the scenario and --set options of the original "
                  "run are used unless given again; they must match)")
      ->type_name("DIR");
  cmd->add_option("-o,--output", *directory, "Run directory (default: output.directory, or out/<scenario name>)");
  cmd->add_flag("--overwrite", *overwrite, "Replace the outputs of a previous run in the run directory");
  cmd->add_flag("-q,--quiet", *quiet, "No progress line and no summary on the terminal");
  cmd->add_option("--threads", *threads, "Threads of the run (default: all cores on a mesh of 4096 elements or more, else 1)")
      ->check(positive_integer());
  cmd->callback([=, &exit_status] {
    try {
      RunOptions opt;
      std::optional<std::filesystem::path> file = scenario->path();
      std::vector<std::string> overrides = scenario->overrides;
      if (!restart->empty()) {
        if (!directory->empty() && *directory != *restart)
          throw InputError("--restart " + *restart + " continues the run in its own directory; drop -o " + *directory);
        if (run_completed(*restart)) {  // with or without a checkpoint: nothing to continue
          say_already_completed(*restart);
          exit_status = kExitSuccess;
          return;
        }
        const CheckpointInfo info = read_checkpoint_info(*restart);
        if (!file && overrides.empty()) file = info.scenario_file, overrides = info.overrides;
        opt.restart = true;
        *directory = *restart;
      }
      if (!checkpoint_every->empty()) opt.checkpoint_every = checkpoint_interval(*checkpoint_every);
      Scenario s = load_scenario(file, overrides);
      if (!*quiet) print_warnings(s);
      Simulation sim(std::move(s));
      opt.directory = *directory;
      opt.overwrite = *overwrite;
      opt.threads = *threads;
      opt.progress = *quiet ? ProgressMode::off : isatty(STDERR_FILENO) ? ProgressMode::terminal : ProgressMode::log;
      const RunOutcome r = sim.run(opt);
      if (r.already_completed) {
        say_already_completed(r.directory);
        exit_status = kExitSuccess;
        return;
      }
      report_outcome(r, sim.scenario().output.figures, *quiet);
      exit_status = r.ok() ? kExitSuccess : kExitRunFailed;
    } catch (const InputError& e) {
      std::cerr << "wheelsoil: error: " << e.what() << "\n";
      exit_status = kExitBadInput;
    } catch (const OutputDirectoryInUse& e) {
      std::cerr << "wheelsoil: error: " << e.what() << "\n";
      exit_status = kExitBadInput;
    } catch (const CheckpointError& e) {
      std::cerr << "wheelsoil: error: cannot restart: " << e.what() << "\n";
      exit_status = kExitBadInput;
    }
  });
}

}  // namespace wheelsoil::app
