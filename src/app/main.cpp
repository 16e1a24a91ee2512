// wheelsoil: transient high-speed wheel-soil interaction by the control-volume finite element
// method. Sample runs:
//   wheelsoil run                          # reference landing on soil A into out/reference
//   wheelsoil run scenarios/thesis/landing-soil-a.toml -o out/a --set wheel.radius=0.8
//   wheelsoil info scenarios/thesis/landing-soil-a.toml
//   wheelsoil grid examples/grids/triangle.toml -o out/triangle
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/runtime_environment.hpp"
#include "wheelsoil/version.hpp"

namespace {

// A command-line error as one line: what was wrong and where the help is.
std::string one_line_failure(const CLI::App* app, const CLI::Error& e) {
  const std::vector<CLI::App*> used = app->get_subcommands();
  const std::string help =
      used.empty() ? "wheelsoil --help" : "wheelsoil " + used.front()->get_name() + " --help";
  return std::string("wheelsoil: error: ") + e.what() + " (see " + help + ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  wheelsoil::app::prefer_runtime_environment(argv);
  CLI::App app{"wheelsoil: transient high-speed wheel-soil interaction (2-D CVFEM)", "wheelsoil"};
  app.failure_message(one_line_failure);
  app.set_version_flag("--version", std::string("wheelsoil ") + wheelsoil::kVersion);
  app.require_subcommand(1);
  int exit_status = wheelsoil::app::kExitSuccess;
  wheelsoil::app::add_run_command(app, exit_status);
  wheelsoil::app::add_info_command(app, exit_status);
  wheelsoil::app::add_grid_command(app, exit_status);
  wheelsoil::app::add_plot_command(app, exit_status);
  wheelsoil::app::add_sweep_command(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : wheelsoil::app::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "wheelsoil: error: " << e.what() << "\n";
    return wheelsoil::app::kExitRunFailed;
  }
  return exit_status;
}
