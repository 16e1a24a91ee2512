// `wheelsoil grid GRID.toml [-o DIR]` (model.md 6, 12): body-fitted orthogonal grid generation by
// dynamic relaxation. Sample runs:
//   wheelsoil grid examples/grids/triangle.toml                  # into out/grid/triangle
//   wheelsoil grid examples/grids/circle.toml -o out/circle --overwrite
//   wheelsoil grid examples/grids/triangle.toml --convergence-table   # Table 6.1 study, Markdown
// Writes DIR/grid.vtu (ParaView), DIR/grid.json (model.md 12 keys) and DIR/grid.png (drawn by
// scripts/plot_grid.py with /usr/bin/python3, app/script_launcher.hpp). Both files are written
// atomically. Exit status: 0 converged, 1 not converged (the
// files are written all the same), 2 bad input.
#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/script_launcher.hpp"
#include "grid/grid_output.hpp"
#include "grid/grid_spec.hpp"
#include "output/output_files.hpp"

namespace wheelsoil::app {

namespace {

struct GridOptions {
  std::string file;
  std::string directory;
  bool overwrite = false;
  bool no_plot = false;
  bool convergence_table = false;
};

// Runs scripts/plot_grid.py; a failure is a warning, not an error: the grid files are written.
void plot_grid(const std::filesystem::path& directory) {
  const ScriptRun run = run_script("plot_grid.py", {directory.string()});
  if (!run.exited())
    std::cerr << "wheelsoil grid: warning: " << run.problem << "; no grid.png\n";
  else if (run.exit_status != 0)
    std::cerr << "wheelsoil grid: warning: plot_grid.py failed (exit status " << run.exit_status
              << "); no grid.png\n";
}

// The tolerance study of the thesis's Table 6.1, as a Markdown table on standard output.
int print_convergence_table(GridSpec spec) {
  constexpr std::array<double, 5> tolerances{1e-1, 1e-2, 1e-3, 1e-4, 1e-5};
  constexpr std::array<int, 5> source_steps{16, 132, 337, 706,
                                            1311};  // Table 6.1, triangular domain
  std::cout
      << "| tolerance | source time steps (Table 6.1) | iterations | converged | "
         "mean orthogonality deviation (deg) | max orthogonality deviation (deg) | scale factor |\n"
      << "|---|---|---|---|---|---|---|\n";
  bool all = true;
  for (std::size_t k = 0; k < tolerances.size(); ++k) {
    spec.relaxation.tolerance = tolerances[k];
    const GridResult r = generate_grid(spec);
    all = all && r.converged;
    char line[256];
    std::snprintf(line, sizeof line, "| %.0e | %d | %d | %s | %.3f | %.3f | %.4f |\n",
                  tolerances[k], source_steps[k], r.iterations, r.converged ? "yes" : "no",
                  r.quality.mean_orthogonality_deviation_deg,
                  r.quality.max_orthogonality_deviation_deg, r.scale_factor);
    std::cout << line;
  }
  return all ? kExitSuccess : kExitRunFailed;
}

int run_grid(const GridOptions& o) {
  GridSpec spec;
  try {
    spec = load_grid_file(o.file);
  } catch (const GridInputError& e) {
    std::cerr << "wheelsoil grid: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    if (o.convergence_table) return print_convergence_table(spec);

    const std::filesystem::path directory =
        o.directory.empty()
            ? std::filesystem::path("out") / "grid" / std::filesystem::path(o.file).stem()
            : std::filesystem::path(o.directory);
    if (std::filesystem::exists(directory / "grid.json") && !o.overwrite) {
      std::cerr << "wheelsoil grid: error: " << directory.string()
                << " already holds a grid (grid.json); use --overwrite or another -o DIR\n";
      return kExitBadInput;
    }
    std::filesystem::create_directories(directory);

    const GridResult result = generate_grid(spec);
    write_grid_vtu(result.mesh, directory / "grid.vtu");
    write_file_atomically(directory / "grid.json", grid_report(spec, result).dump(2) + "\n");
    std::cout << o.file << ": " << result.message << "\n"
              << "  scale factor " << result.scale_factor << ", orthogonality deviation mean "
              << result.quality.mean_orthogonality_deviation_deg << " deg, max "
              << result.quality.max_orthogonality_deviation_deg << " deg, min cell area "
              << result.quality.min_cell_area << " m^2, inverted cells "
              << result.quality.inverted_cells << "\n"
              << "  wrote " << (directory / "grid.vtu").string() << ", grid.json"
              << (o.no_plot ? "" : ", grid.png") << "\n";
    std::cout.flush();
    if (!o.no_plot) plot_grid(directory);
    if (!result.converged) {
      std::cerr << "wheelsoil grid: error: " << result.message << "\n";
      return kExitRunFailed;
    }
    return kExitSuccess;
  } catch (const GridInputError& e) {
    std::cerr << "wheelsoil grid: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "wheelsoil grid: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_grid_command(CLI::App& app, int& exit_status) {
  auto* cmd = app.add_subcommand("grid",
                                 "Generate a body-fitted orthogonal grid from a grid file (docs/model.md "
                                 "6.4): grid.vtu, grid.json, grid.png");
  auto o = std::make_shared<GridOptions>();
  cmd->add_option("grid_file", o->file, "Grid file (TOML, model.md 6.4)")->required();
  cmd->add_option("-o,--output", o->directory, "Output directory (default out/grid/<file stem>)");
  cmd->add_flag("--overwrite", o->overwrite, "Write into a directory that already holds a grid");
  cmd->add_flag("--no-plot", o->no_plot, "Do not draw grid.png");
  cmd->add_flag(
      "--convergence-table", o->convergence_table,
      "Print the tolerance study of the thesis's Table 6.1 (tolerances 1e-1 to 1e-5) as a Markdown "
      "table instead of writing files");
  cmd->callback([o, &exit_status] { exit_status = run_grid(*o); });
}

}  // namespace wheelsoil::app
