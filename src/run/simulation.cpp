#include "run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <csignal>
#include <fstream>
#include <optional>
#include <sstream>

#include "output/field_snapshots.hpp"
#include "output/history.hpp"
#include "output/output_files.hpp"
#include "output/probes.hpp"
#include "run/interrupt.hpp"
#include "run/run_guards.hpp"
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

}  // namespace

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
  // Field by field: the struct has padding, whose bytes must not reach the checkpoint.
  void save(ArchiveWriter& a) const {
    for (double v : {peak_drag_ratio, t_peak_drag, peak_sinkage_ratio, t_peak_sinkage}) a.value("results.value", v);
    a.value("results.max_contact_nodes", max_contact_nodes);
    a.value("results.any_wheel", any_wheel);
  }
  void load(ArchiveReader& a) {
    for (double* v : {&peak_drag_ratio, &t_peak_drag, &peak_sinkage_ratio, &t_peak_sinkage}) a.value("results.value", *v);
    a.value("results.max_contact_nodes", max_contact_nodes);
    a.value("results.any_wheel", any_wheel);
  }
};

namespace {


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

struct Simulation::LoopState {
  long long step = 0;
  std::size_t next_snapshot = 0;
  double initial_kinetic = 0.0;
  long long checkpoints = 0;  // checkpoints written by the checkpoint_every schedule
  ResultsTracker results;
  std::vector<std::pair<double, std::string>> field_entries;
  long history_offset = -1, contacts_offset = -1, probes_offset = -1;
};

std::uint64_t Simulation::scenario_hash() const {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : scenario_.inputs.dump()) h = (h ^ c) * 1099511628211ULL;
  return h;
}

namespace {
constexpr char kCheckpointMagic[] = "wheelsoil-checkpoint-1";
}

void Simulation::save_checkpoint(const std::filesystem::path& dir, const LoopState& st) {
  ArchiveWriter a;
  a.text("magic", kCheckpointMagic);
  nlohmann::json meta;
  meta["version"] = kVersion;
  meta["scenario_hash"] = scenario_hash();
  meta["scenario_file"] = scenario_.file ? std::filesystem::absolute(*scenario_.file).string() : std::string();
  meta["overrides"] = scenario_.overrides;
  meta["step"] = st.step;
  meta["time"] = integrator_->time();
  a.text("meta", meta.dump());
  a.value("loop.step", st.step);
  a.value("loop.next_snapshot", st.next_snapshot);
  a.value("loop.initial_kinetic", st.initial_kinetic);
  a.value("loop.checkpoints", st.checkpoints);
  st.results.save(a);
  nlohmann::json entries = st.field_entries;
  a.text("loop.field_entries", entries.dump());
  a.value("loop.history_offset", st.history_offset);
  a.value("loop.contacts_offset", st.contacts_offset);
  a.value("loop.probes_offset", st.probes_offset);
  integrator_->save(a);
  soil_->save(a);
  if (wheel_) wheel_->save(a);
  write_file_atomically(dir / "checkpoint.bin", a.bytes());
}

namespace {
// Reads DIR/checkpoint.bin once: its header into `info`; the reader is left at the state records.
ArchiveReader open_checkpoint(const std::filesystem::path& run_directory, CheckpointInfo& info) {
  const std::filesystem::path file = run_directory / "checkpoint.bin";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(file.string() + ": no checkpoint to restart from (was the run started with --checkpoint-every, or interrupted?)");
  std::stringstream bytes;
  bytes << in.rdbuf();
  ArchiveReader a(bytes.str());
  if (a.text("magic") != kCheckpointMagic) throw CheckpointError(file.string() + " is not a wheelsoil checkpoint");
  // Fix: a damaged "meta" record escaped as a JSON exception (exit 1, "parse error at byte ...");
  // it is a checkpoint that cannot be used (exit 2, "cannot restart").
  try {
    const nlohmann::json meta = nlohmann::json::parse(a.text("meta"));
    info.version = meta.at("version").get<std::string>();
    info.scenario_hash = meta.at("scenario_hash").get<std::uint64_t>();
    const std::string scenario_file = meta.at("scenario_file").get<std::string>();
    if (!scenario_file.empty()) info.scenario_file = scenario_file;
    info.overrides = meta.at("overrides").get<std::vector<std::string>>();
    info.step = meta.at("step").get<long long>();
    info.time = meta.at("time").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError(file.string() + " is damaged (its meta record: " + e.what() + ")");
  }
  return a;
}
}  // namespace

CheckpointInfo read_checkpoint_info(const std::filesystem::path& run_directory) {
  CheckpointInfo info;
  open_checkpoint(run_directory, info);
  return info;
}

void Simulation::load_checkpoint(const std::filesystem::path& dir, LoopState& st) {
  CheckpointInfo info;
  ArchiveReader a = open_checkpoint(dir, info);
  if (info.version != kVersion)
    throw CheckpointError((dir / "checkpoint.bin").string() + " was written by wheelsoil " + info.version +
                          "; this is wheelsoil " + kVersion + ", which cannot continue it");
  if (info.scenario_hash != scenario_hash())
    throw CheckpointError((dir / "checkpoint.bin").string() +
                          " belongs to another scenario (its inputs differ from this one's); restart with "
                          "the scenario file and --set options of the original run");
  a.value("loop.step", st.step);
  a.value("loop.next_snapshot", st.next_snapshot);
  a.value("loop.initial_kinetic", st.initial_kinetic);
  a.value("loop.checkpoints", st.checkpoints);
  st.results.load(a);
  st.field_entries = nlohmann::json::parse(a.text("loop.field_entries")).get<std::vector<std::pair<double, std::string>>>();
  a.value("loop.history_offset", st.history_offset);
  a.value("loop.contacts_offset", st.contacts_offset);
  a.value("loop.probes_offset", st.probes_offset);
  integrator_->load(a);
  soil_->load(a);
  if (wheel_) wheel_->load(a);
}

RunOutcome Simulation::run(const RunOptions& options) {
  RunOutcome out;
  out.directory = options.directory.empty() ? scenario_.output.directory : options.directory;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  LoopState st;
  if (options.restart) load_checkpoint(out.directory, st);
  else prepare_run_directory(out.directory, options.overwrite);
  if (options.handle_signals) install_interrupt_handlers();

  const OutputParameters& o = scenario_.output;
  ProbeWriter probes(*soil_, o.probes);
  probes.open(out.directory / "probes.csv", st.probes_offset);
  HistoryWriter history;
  history.open(out.directory / "history.csv", wheel_ ? out.directory / "contacts.csv" : std::filesystem::path(),
               st.history_offset, st.contacts_offset);

  // Snapshot times, ascending: the given list and every snapshot_every.
  std::vector<double> snapshots = o.snapshot_times;
  if (o.snapshot_every)
    for (double ts = *o.snapshot_every; ts <= scenario_.solver.end_time * (1.0 + 1e-12); ts += *o.snapshot_every)
      snapshots.push_back(ts);
  std::sort(snapshots.begin(), snapshots.end());
  std::optional<FieldSnapshotWriter> fields;
  if (o.vtk) {
    fields.emplace(out.directory);
    fields->restore(st.field_entries);
  }

  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t updates_start = soil_->element_updates();
  ProgressLine progress(options.progress);
  const double end_time = scenario_.solver.end_time;
  out.status = "completed";
  out.end_reason = "end time reached";
  HistoryRow row = make_history_row(integrator_->time(), *soil_, wheel_.get());
  if (!options.restart) {
    // The kinetic energy before the first update (the history's is after it, see history.hpp).
    st.initial_kinetic = soil_->kinetic_energy() + (wheel_ ? wheel_->kinetic_energy() : 0.0);
    st.results.add(row);
    history.write(row);
    probes.write(*soil_, integrator_->time());
    if (fields) fields->write(integrator_->time(), *soil_, wheel_.get());
  }
  RunGuards guards(GuardLimits{}, initial_stable_dt_, st.initial_kinetic);
  auto checkpoint = [&] {
    st.history_offset = history.history_position();
    st.contacts_offset = history.contacts_position();
    st.probes_offset = probes.position();
    if (fields) st.field_entries = fields->entries();
    save_checkpoint(out.directory, st);
  };
  const double x_front = soil_->mesh().x[soil_->mesh().node(soil_->mesh().imax, 0)];
  try {
    while (true) {
      if (integrator_->time() >= end_time * (1.0 - 1e-12)) break;
      if (st.step >= scenario_.solver.max_steps) {
        out.end_reason = "max_steps reached";
        break;
      }
      if (wheel_ && wheel_->x() + wheel_->radius() >= x_front) {
        out.end_reason = "the wheel reached the front end of the domain";
        break;
      }
      integrator_->step(*system_);
      ++st.step;
      const double t = integrator_->time();
      const bool snapshot = st.next_snapshot < snapshots.size() && t >= snapshots[st.next_snapshot] * (1.0 - 1e-12);
      if (st.step % o.history_every == 0 || snapshot) {
        row = make_history_row(t, *soil_, wheel_.get());
        st.results.add(row);
        history.write(row);
        probes.write(*soil_, t);
        if (const auto reason = guards.check(st.step, row, *soil_, *integrator_, wheel_.get())) {
          out.status = "stopped: " + *reason;
          // Fix: a stopped run reported "end time reached" as its end reason (CLI line, summary).
          out.end_reason = "stopped by a run guard";
          break;
        }
      }
      if (snapshot) {
        if (wheel_) history.write_contacts(t, *wheel_);
        if (fields) fields->write(t, *soil_, wheel_.get());
        while (st.next_snapshot < snapshots.size() && t >= snapshots[st.next_snapshot] * (1.0 - 1e-12)) ++st.next_snapshot;
      }
      if (interrupt_requested()) {
        out.status = "interrupted";
        out.end_reason = std::string("signal ") + (interrupt_signal() == SIGTERM ? "SIGTERM" : "SIGINT") +
                         " at step " + std::to_string(st.step) + ", t = " + std::to_string(t) + " s";
        checkpoint();
        break;
      }
      if (options.checkpoint_every && t >= double(st.checkpoints + 1) * *options.checkpoint_every) {
        st.checkpoints = (long long)(t / *options.checkpoint_every);
        checkpoint();
      }
      progress.update(t, end_time, st.step);
    }
  } catch (const InvertedElementError& e) {
    out.status = "stopped: " + std::string(e.what()) + " at step " + std::to_string(st.step + 1) + ", t = " +
                 std::to_string(integrator_->time()) + " s; likely cause: a mesh too coarse for the deformation "
                 "under the wheel or a surface load, or a time step too large (reduce solver.safety)";
    out.end_reason = "stopped by an inverted element";
  }
  progress.finish();
  // The last state always closes the history and the contact snapshots.
  if (row.time != integrator_->time()) {
    row = make_history_row(integrator_->time(), *soil_, wheel_.get());
    st.results.add(row);
    history.write(row);
  }
  if (wheel_) history.write_contacts(integrator_->time(), *wheel_);
  // A last field snapshot at the end of the run (also after a failure: the state it stopped in).
  if (fields && (fields->entries().empty() || fields->entries().back().first != integrator_->time()))
    fields->write(integrator_->time(), *soil_, wheel_.get());
  history.flush();
  probes.flush();
  out.steps = st.step;
  out.end_time = integrator_->time();
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double initial_kinetic = st.initial_kinetic;
  ResultsTracker& results = st.results;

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
