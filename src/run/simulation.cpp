#include "run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "output/field_snapshots.hpp"
#include "output/history.hpp"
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

// Peaks of the history (SPEC 12 `results`).
struct ResultsTracker {
  double peak_drag_ratio = -1e300, t_peak_drag = 0.0;
  double peak_sinkage_ratio = -1e300, t_peak_sinkage = 0.0;
  int max_contact_nodes = 0;
  bool any_wheel = false;
  void add(const HistoryRow& h) {
    if (!std::isfinite(h.drag_ratio)) return;
    any_wheel = true;
    if (h.drag_ratio > peak_drag_ratio) peak_drag_ratio = h.drag_ratio, t_peak_drag = h.time;
    if (h.sinkage_ratio > peak_sinkage_ratio) peak_sinkage_ratio = h.sinkage_ratio, t_peak_sinkage = h.time;
    max_contact_nodes = std::max(max_contact_nodes, h.n_contact);
  }
  nlohmann::json to_json() const {
    nlohmann::json j;
    if (!any_wheel) return j;
    j["peak_drag_ratio"] = peak_drag_ratio;
    j["t_peak_drag"] = t_peak_drag;
    j["peak_sinkage_ratio"] = peak_sinkage_ratio;
    j["t_peak_sinkage"] = t_peak_sinkage;
    j["max_contact_nodes"] = max_contact_nodes;
    return j;
  }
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
  if (scenario_.wheel.enabled) {
    try {
      wheel_ = std::make_unique<WheelSoilContact>(scenario_.wheel, scenario_.contact, *soil_);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("[wheel]: ") + e.what());
    }
  }
  system_ = std::make_unique<SoilSystem>(*soil_, wheel_.get());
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
  HistoryWriter history;
  history.open(out.directory / "history.csv", wheel_ ? out.directory / "contacts.csv" : std::filesystem::path());

  // Snapshot times, ascending: the given list and every snapshot_every.
  std::vector<double> snapshots = o.snapshot_times;
  if (o.snapshot_every)
    for (double ts = *o.snapshot_every; ts <= scenario_.solver.end_time * (1.0 + 1e-12); ts += *o.snapshot_every)
      snapshots.push_back(ts);
  std::sort(snapshots.begin(), snapshots.end());
  std::size_t next_snapshot = 0;
  std::optional<FieldSnapshotWriter> fields;
  if (o.vtk) fields.emplace(out.directory);

  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t updates_start = soil_->element_updates();
  ProgressLine progress(options.progress);
  const double end_time = scenario_.solver.end_time;
  out.status = "completed";
  out.end_reason = "end time reached";
  long long step = 0;
  HistoryRow row = make_history_row(integrator_->time(), *soil_, wheel_.get());
  const double initial_kinetic = row.ke_soil + row.ke_wheel;
  ResultsTracker results;
  results.add(row);
  history.write(row);
  probes.write(*soil_, integrator_->time());
  if (fields) fields->write(integrator_->time(), *soil_, wheel_.get());
  const double x_front = soil_->mesh().x[soil_->mesh().node(soil_->mesh().imax, 0)];
  try {
    while (true) {
      if (integrator_->time() >= end_time * (1.0 - 1e-12)) break;
      if (step >= scenario_.solver.max_steps) {
        out.end_reason = "max_steps reached";
        break;
      }
      if (wheel_ && wheel_->x() + wheel_->radius() >= x_front) {
        out.end_reason = "the wheel reached the front end of the domain";
        break;
      }
      integrator_->step(*system_);
      ++step;
      const double t = integrator_->time();
      const bool snapshot = next_snapshot < snapshots.size() && t >= snapshots[next_snapshot] * (1.0 - 1e-12);
      if (step % o.history_every == 0 || snapshot) {
        row = make_history_row(t, *soil_, wheel_.get());
        results.add(row);
        history.write(row);
        probes.write(*soil_, t);
        if (!state_is_finite(*soil_) || !std::isfinite(row.work_external + row.ke_wheel)) {
          out.status = "stopped: non-finite displacement or velocity at step " + std::to_string(step) +
                       ", t = " + std::to_string(t) + " s (time step too large? try a smaller solver.safety)";
          break;
        }
      }
      if (snapshot) {
        if (wheel_) history.write_contacts(t, *wheel_);
        if (fields) fields->write(t, *soil_, wheel_.get());
        while (next_snapshot < snapshots.size() && t >= snapshots[next_snapshot] * (1.0 - 1e-12)) ++next_snapshot;
      }
      progress.update(t, end_time, step);
    }
  } catch (const InvertedElementError& e) {
    out.status = "stopped: " + std::string(e.what()) + " at step " + std::to_string(step + 1) + ", t = " +
                 std::to_string(integrator_->time()) + " s (mesh too coarse for the deformation, or time step too large)";
  }
  progress.finish();
  // The last state always closes the history and the contact snapshots.
  if (row.time != integrator_->time()) {
    row = make_history_row(integrator_->time(), *soil_, wheel_.get());
    results.add(row);
    history.write(row);
  }
  if (wheel_) history.write_contacts(integrator_->time(), *wheel_);
  // A last field snapshot at the end of the run (also after a failure: the state it stopped in).
  if (fields && (fields->entries().empty() || fields->entries().back().first != integrator_->time()))
    fields->write(integrator_->time(), *soil_, wheel_.get());
  history.flush();
  probes.flush();
  out.steps = step;
  out.end_time = integrator_->time();
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary;
  summary["program"] = {{"name", "wheelsoil"}, {"version", kVersion}};
  summary["title"] = scenario_.title;
  summary["inputs"] = scenario_.inputs;
  summary["derived"] = derived();
  nlohmann::json res = results.to_json();
  res["steps"] = out.steps;
  res["end_time"] = out.end_time;
  res["end_reason"] = out.end_reason;
  const double supplied = row.work_external + initial_kinetic;
  res["energy_balance_error"] = supplied != 0.0 ? std::abs(row.energy_residual(initial_kinetic)) / std::abs(supplied) : 0.0;
  res["final"] = {{"time", row.time}, {"x_w", row.x_w}, {"y_w", row.y_w}, {"vx_w", row.vx_w}, {"vy_w", row.vy_w},
                  {"omega", row.omega}, {"sinkage_ratio", row.sinkage_ratio}, {"drag_ratio", row.drag_ratio}};
  if (wheel_) {
    res["unsettled_stick_slip_steps"] = wheel_->unsettled_steps();
    // Work of keeping contact nodes on the circle against the soil forces (SPEC 5.2), J/m: a
    // measure of the kinematic drift, not part of the energy balance.
    res["projection_work"] = wheel_->energies().projection;
  }
  summary["results"] = res;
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
