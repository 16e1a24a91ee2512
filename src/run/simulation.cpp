#include "run/simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "output/output_files.hpp"
#include "output/probes.hpp"
#include "scenario/input_error.hpp"
#include "wheelsoil/version.hpp"

namespace wheelsoil {

namespace {

// Progress on a terminal: simulated time, percentage, steps per second, ETA.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), start_(clock::now()), last_(start_) {}
  void update(double t, double end_time, long long steps) {
    if (!enabled_) return;
    const auto now = clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double fraction = std::min(1.0, t / end_time);
    const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r  t = %.5f s (%5.1f %%)  %8.0f steps/s  ETA %5.0f s ", t, 100.0 * fraction,
                 double(steps) / std::max(wall, 1e-9), eta);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  bool enabled_;
  clock::time_point start_, last_;
};

bool state_is_finite(const SoilModel& soil) {
  const NodalState& s = soil.nodes();
  double sum = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n) sum += s.ux[n] + s.uy[n] + s.vx[n] + s.vy[n];
  return std::isfinite(sum);
}

}  // namespace

Simulation::Simulation(Scenario scenario) : scenario_(std::move(scenario)) {
  try {
    soil_ = std::make_unique<SoilModel>(build_mesh(scenario_), make_constitutive_model(scenario_.soil_model),
                                        scenario_.soil, scenario_.boundaries);
  } catch (const InvertedElementError& e) {
    throw InputError(std::string("the soil mesh is not valid: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("the scenario cannot be run: ") + e.what());
  }
  system_ = std::make_unique<SoilSystem>(*soil_);
  const SolverParameters& p = scenario_.solver;
  integrator_ = make_integrator(p.integrator, p.time_step, p.beta, p.gamma);
  integrator_->initialize(*system_, 0.0);
  initial_stable_dt_ = integrator_->stable_dt();
  if (p.time_step.fixed_dt && *p.time_step.fixed_dt > initial_stable_dt_)
    throw InputError("key 'solver.dt': expected a time step at most the stability limit " +
                     std::to_string(initial_stable_dt_) + " s (SPEC 2.6); found " +
                     std::to_string(*p.time_step.fixed_dt) + " s");
}

Simulation::~Simulation() = default;

nlohmann::json Simulation::derived() const {
  nlohmann::json d;
  d["dt"] = integrator_->next_dt();
  d["stable_dt"] = initial_stable_dt_;
  d["c_d"] = soil_->dilatational_wave_speed();
  d["c_s"] = soil_->shear_wave_speed();
  d["elements"] = soil_->element_count();
  d["nodes"] = soil_->node_count();
  d["soil_mass_per_width"] = [&] {
    double m = 0.0;
    for (double mk : soil_->nodes().mass) m += mk;
    return m;
  }();
  if (const auto* sls = dynamic_cast<const StandardLinearSolid*>(&soil_->constitutive_model())) {
    d["relaxation_time"] = sls->relaxation_time();
    d["relaxed_modulus"] = sls->relaxed_modulus();
  }
  return d;
}

RunOutcome Simulation::run(const RunOptions& options) {
  RunOutcome out;
  out.directory = options.directory.empty() ? scenario_.output.directory : options.directory;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  prepare_run_directory(out.directory, options.overwrite);

  const OutputParameters& o = scenario_.output;
  ProbeWriter probes(*soil_, o.probes);
  probes.open(out.directory / "probes.csv");

  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t updates_start = soil_->element_updates();
  ProgressLine progress(options.progress);
  const double end_time = scenario_.solver.end_time;
  out.status = "completed";
  long long step = 0;
  probes.write(*soil_, integrator_->time());
  try {
    while (integrator_->time() < end_time * (1.0 - 1e-12) && step < scenario_.solver.max_steps) {
      integrator_->step(*system_);
      ++step;
      if (step % o.history_every == 0) {
        probes.write(*soil_, integrator_->time());
        if (!state_is_finite(*soil_)) {
          out.status = "stopped: non-finite displacement or velocity at step " + std::to_string(step) +
                       ", t = " + std::to_string(integrator_->time()) +
                       " s (time step too large? try a smaller solver.safety)";
          break;
        }
      }
      progress.update(integrator_->time(), end_time, step);
    }
  } catch (const InvertedElementError& e) {
    out.status = "stopped: " + std::string(e.what()) + " at step " + std::to_string(step + 1) + ", t = " +
                 std::to_string(integrator_->time()) + " s (mesh too coarse for the deformation, or time step too large)";
  }
  progress.finish();
  probes.flush();
  out.steps = step;
  out.end_time = integrator_->time();
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary;
  summary["program"] = {{"name", "wheelsoil"}, {"version", kVersion}};
  summary["title"] = scenario_.title;
  summary["inputs"] = scenario_.inputs;
  summary["derived"] = derived();
  summary["results"] = {{"steps", out.steps}, {"end_time", out.end_time}};
  const double updates = double(soil_->element_updates() - updates_start);
  summary["run"] = {{"wall_seconds", out.wall_seconds},
                    {"threads", threads},
                    {"element_updates_per_second", updates / std::max(out.wall_seconds, 1e-9)},
                    {"status", out.status},
                    {"warnings", scenario_.warnings}};
  write_file_atomically(out.directory / "summary.json", summary.dump(2) + "\n");
  return out;
}

}  // namespace wheelsoil
