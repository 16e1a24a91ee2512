// Simulation::run: the whole run with its outputs, in phases (open, advance, finish).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>

#include "output/bottom_settlement.hpp"
#include "output/output_files.hpp"
#include "output/wheel_measures.hpp"
#include "output/run_outputs.hpp"
#include "output/summary.hpp"
#include "output/surface_rut.hpp"
#include "run/interrupt.hpp"
#include "run/thread_count.hpp"
#include "run/mesh_quality_tracker.hpp"
#include "run/results_tracker.hpp"
#include "run/run_guards.hpp"
#include "run/simulation.hpp"
#include "wheelsoil/version.hpp"

namespace wheelsoil {


namespace {

// What a run measures of one wheel beside its history columns: its peaks, its measures (model.md
// 10.1) and the bottom's settlement under its path, from its x at t = 0, one sample a history row
// (output/bottom_settlement.hpp).
struct WheelRun {
  const WheelInstance* wheel;
  WheelPeaks peaks;
  WheelMeasures measures;
  double x_start = 0.0;
  BottomSettlementHistory bottom;

  WheelRun(const WheelInstance& w, double gravity)
      : wheel(&w),
        peaks{w.instance().prefix()},
        measures(w.wheel->load_y_per_width(),
                 w.spec->wheel.motion == WheelMotion::gear ? (w.spec->gear.sprung_mass + w.spec->wheel.mass) * gravity
                                                           : 0.0,
                 w.wheel->width(), w.instance().prefix()) {}
  const std::string& prefix() const { return wheel->instance().prefix(); }
  double column(const HistoryRecord& row, const char* name) const { return row.value(prefix(), name); }
  void visit(Archive& a) {
    ArchivePrefix scope(a, prefix());
    peaks.visit(a);
    a.value("run.x_start", x_start);
    a.array("run.bottom_time", bottom.time, true);
    a.array("run.bottom_settlement", bottom.settlement, true);
    measures.visit(a);
  }
  // A warning about this wheel, with its name where the wheels are named.
  std::string about(const std::string& warning) const {
    if (warning.empty() || !wheel->instance().named()) return warning;
    return wheel->instance().label("wheel") + ": " + warning;
  }
};

}  // namespace

// The state of one run() beside the simulation's: outputs, guards, peaks, checkpoint schedule.
struct Simulation::Run {
  Simulation& sim;
  const RunOptions& options;
  RunOutcome out;
  int threads = 1;
  double initial_kinetic = 0.0;  // before the first update (the history's is after it)
  long long checkpoints = 0;     // checkpoints written by the checkpoint_every schedule
  ResultsTracker results;
  OutputPositions restart_positions;
  std::optional<RunOutputs> outputs;
  std::optional<RunGuards> guards;
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
  std::uint64_t updates_start = 0;
  MeshQualityTracker quality;
  std::vector<WheelRun> wheels;  // one per wheel of the simulation
  std::vector<const SoilContactInterface*> contacts;

  Run(Simulation& s, const RunOptions& o) : sim(s), options(o), contacts(s.contacts()) {
    for (const WheelInstance& w : sim.wheels_) wheels.emplace_back(w, sim.soil_->settings().gravity);
  }
  bool named_wheels() const { return !wheels.empty() && wheels.front().wheel->instance().named(); }

  // Loop state beside the simulation's own, in checkpoint order.
  void visit_progress(Archive& a) {
    a.value("run.initial_kinetic", initial_kinetic);
    a.value("run.checkpoints", checkpoints);
    results.visit(a);
    a.value("run.history_offset", restart_positions.history);
    a.value("run.contacts_offset", restart_positions.contacts);
    a.value("run.probes_offset", restart_positions.probes);
    a.value("run.next_snapshot", restart_positions.next_snapshot);
    quality.visit(a);
    for (WheelRun& w : wheels) w.visit(a);
    nlohmann::json entries = restart_positions.field_entries;
    std::string text = entries.dump();
    a.text("run.field_entries", text);
    if (a.loading())
      restart_positions.field_entries =
          nlohmann::json::parse(text).get<std::vector<std::pair<double, std::string>>>();
  }

  void save_checkpoint() {
    restart_positions = outputs->positions();
    CheckpointInfo info;
    info.version = kVersion;
    info.scenario_hash = sim.scenario_hash();
    if (sim.scenario_.file) info.scenario_file = std::filesystem::absolute(*sim.scenario_.file);
    info.overrides = sim.scenario_.overrides;
    info.step = sim.steps_;
    info.time = sim.time();
    ArchiveWriter writer = begin_checkpoint(info);
    Archive a(writer);
    visit_progress(a);
    sim.visit(a);
    write_checkpoint(out.directory, writer);
  }

  void load_checkpoint() {
    CheckpointInfo info;
    ArchiveReader reader = open_checkpoint(out.directory, info);
    const std::string file = (out.directory / "checkpoint.bin").string();
    if (info.version != kVersion)
      throw CheckpointError(file + " was written by wheelsoil " + info.version + "; this is wheelsoil " + kVersion +
                            ", which cannot continue it");
    if (info.scenario_hash != sim.scenario_hash())
      throw CheckpointError(file +
                            " belongs to another scenario (its inputs differ from this one's); restart with "
                            "the scenario file and --set options of the original run");
    Archive a(reader);
    visit_progress(a);
    sim.visit(a);
  }

  void open() {
    out.directory = options.directory.empty() ? sim.scenario_.output.directory : options.directory;
    threads = options.threads > 0 ? options.threads
                                  : default_thread_count(sim.soil_->element_count(), kAvailableThreads);
    omp_set_num_threads(threads);
    if (options.restart) {
      load_checkpoint();  // refuses a checkpoint of another scenario or version first
      // A completed run is not computed again from its last checkpoint: its outputs stay as they
      // are.
      if (run_completed(out.directory)) {
        out.status = "completed";
        out.end_reason = "completed before this restart";
        out.already_completed = true;
        return;
      }
    } else {
      prepare_run_directory(out.directory, options.overwrite);
    }
    if (options.handle_signals) install_interrupt_handlers();
    outputs.emplace(out.directory, sim.scenario_.output, sim.scenario_.solver.end_time, sim.time(), *sim.system_,
                    contacts, options.restart ? &restart_positions : nullptr);
    wall_start = std::chrono::steady_clock::now();
    updates_start = sim.soil_->element_updates();
    out.status = "completed";
    if (!options.restart) {
      initial_kinetic = sim.kinetic_energy();
      const HistoryRecord& first = outputs->write_initial(sim.time());
      for (WheelRun& w : wheels) w.x_start = w.column(first, "x_w");
      track_row(first);
    }
    guards.emplace(GuardLimits{}, sim.initial_stable_dt_, initial_kinetic);
  }

  // The outputs of the step just taken; false when a run guard stops the run.
  bool write_step_outputs() {
    const double t = sim.time();
    if (const HistoryRecord* row = outputs->write_history(sim.steps_, t)) {
      track_row(*row);
      if (const auto reason = guards->check(sim.steps_, *row, *sim.soil_, *sim.integrator_, contacts)) {
        out.status = "stopped: " + *reason;
        out.end_reason = "stopped by a run guard";
        return false;
      }
    }
    outputs->write_snapshots(t);
    return true;
  }

  // False when a signal stops the run (after a checkpoint).
  bool handle_interrupt_and_checkpoints() {
    const double t = sim.time();
    if (interrupt_requested()) {
      out.status = "interrupted";
      out.end_reason = std::string("signal ") + (interrupt_signal() == SIGTERM ? "SIGTERM" : "SIGINT") + " at step " +
                       std::to_string(sim.steps_) + ", t = " + std::to_string(t) + " s";
      save_checkpoint();
      return false;
    }
    if (options.checkpoint_every && t >= double(checkpoints + 1) * *options.checkpoint_every) {
      checkpoints = (long long)(t / *options.checkpoint_every);
      save_checkpoint();
    }
    return true;
  }

  void advance() {
    ProgressLine progress(options.progress);
    try {
      while (true) {
        if (const auto reason = sim.stop_reason()) {
          out.end_reason = *reason;
          break;
        }
        sim.step();
        if (!write_step_outputs() || !handle_interrupt_and_checkpoints()) break;
        progress.update(sim.time(), sim.scenario_.solver.end_time, sim.steps_);
      }
    } catch (const InvertedElementError& e) {
      out.status = "stopped: " + std::string(e.what()) + " at step " + std::to_string(sim.steps_ + 1) + ", t = " +
                   std::to_string(sim.time()) + " s" + wheel_relative_to(e) +
                   (sim.ale_ ? "; likely cause: a deformation larger than the ALE mesh's motion can follow (the crest "
                               "of a bow wave one element wide, docs/large-deformation.md; a surface load that "
                               "crushes the top row: a load or a soil out of the model's range)"
                             : "; likely cause: a deformation larger than a mesh that moves with the soil can follow "
                               "(under a wheel's shear neither a finer mesh nor a smaller time step was found to "
                               "help, docs/model.md 11: solver.mesh_motion = \"ale\" carries larger ones, "
                               "docs/large-deformation.md; a surface load that crushes the top row: a load or a soil "
                               "out of the model's range)");
      out.end_reason = "stopped by an inverted element";
      const double xc = 0.25 * (e.corners.x[0] + e.corners.x[1] + e.corners.x[2] + e.corners.x[3]);
      quality.inverted(sim.time(), e.element, e.i, e.j, xc, nearest_wheel_x(xc));
    }
    progress.finish();
  }

  // The wheel whose centre is nearest to x (null without a wheel).
  const RigidWheel* nearest_wheel(double x) const {
    const RigidWheel* nearest = nullptr;
    for (const WheelInstance& w : sim.wheels_)
      if (!nearest || std::abs(w.wheel->x() - x) < std::abs(nearest->x() - x)) nearest = w.wheel.get();
    return nearest;
  }
  std::optional<double> nearest_wheel_x(double x) const {
    const RigidWheel* w = nearest_wheel(x);
    return w ? std::optional<double>(w->x()) : std::nullopt;
  }

  // ", the wheel's centre 0.12 m ahead of it (x = 1.93 m)": where the wheel nearest to the element
  // was, for a run with one.
  std::string wheel_relative_to(const InvertedElementError& e) const {
    const double xc = 0.25 * (e.corners.x[0] + e.corners.x[1] + e.corners.x[2] + e.corners.x[3]);
    const double yc = 0.25 * (e.corners.y[0] + e.corners.y[1] + e.corners.y[2] + e.corners.y[3]);
    const RigidWheel* w = nearest_wheel(xc);
    if (!w) return "";
    const double dx = w->x() - xc, dy = yc - (w->y() + w->radius());
    const std::string whose = w->instance().label("wheel") + "'s";
    char text[240];
    std::snprintf(text, sizeof text, ", the %s centre %.3g m %s the element's centroid and its lowest point %.3g m %s it",
                  whose.c_str(), std::abs(dx), dx >= 0.0 ? "ahead of" : "behind", std::abs(dy),
                  dy >= 0.0 ? "above" : "below");
    return text;
  }

  // What a history row adds to the run's measures: any run, the soil's peaks and the mesh's shape
  // quality (model.md 2.9, the worst element placed relative to the wheel nearest to it); each
  // wheel's, its peaks, its measures (10.1) and the bottom's settlement under its path so far.
  void track_row(const HistoryRecord& row) {
    results.add(row);
    quality.observe(row.time(), *sim.soil_, nearest_wheel_x(sim.soil_->mesh_quality().worst_centroid_x));
    for (WheelRun& w : wheels) {
      w.peaks.add(row);
      w.measures.add(row);
      w.bottom.add(row.time(), bottom_settlement(*sim.soil_, w.x_start, w.column(row, "x_w")));
    }
  }

  // results.bottom_settlement of a wheel at the end, and the warning of a bottom still sinking.
  void add_bottom_settlement(const WheelRun& w, nlohmann::json& peaks) {
    peaks["bottom_settlement"] = bottom_settlement(*sim.soil_, w.x_start, w.column(outputs->last_record(), "x_w"));
    const std::optional<double> rate = w.bottom.final_rate();
    peaks["bottom_settlement_rate"] = rate ? nlohmann::json(*rate) : nlohmann::json(nullptr);
    if (!rate) return;
    const std::string warning =
        bottom_drift_warning(*rate, sim.time(), w.measures.peak_sinkage(), sim.soil_->has_firm_base());
    if (!warning.empty()) out.warnings.push_back(w.about(warning));
  }

  // results.rut_depth of a wheel that touched down (output/surface_rut.hpp): the surface behind
  // its contact patch since its touch-down.
  void add_rut(const WheelRun& w, const std::vector<SurfaceNodeState>& surface, nlohmann::json& peaks) {
    if (!w.peaks.touched_down) return;
    double rear = w.column(outputs->last_record(), "x_w"), front = rear;
    const std::vector<ContactNodeReport>& nodes = w.wheel->contact->contact_nodes();
    if (!nodes.empty()) rear = front = nodes.front().x;
    for (const ContactNodeReport& n : nodes) rear = std::min(rear, n.x), front = std::max(front, n.x);
    const std::optional<RutMeasure> rut = measure_rut(surface, w.peaks.x_touchdown, rear, front - rear);
    peaks["rut_depth"] = rut ? nlohmann::json(rut->depth) : nlohmann::json(nullptr);
    if (rut) peaks["rut_stretch"] = {rut->x_from, rut->x_to};
    if (!rut) peaks["rut_depth_missing"] = rut_missing_reason(w.peaks.x_touchdown, rear, front - rear);
    peaks["rut_kind"] = rut_kind(sim.soil_->constitutive_model().plastic_state() != nullptr);
  }

  // The results of one wheel: its peaks, rut, bottom settlement, measures and their warnings, and
  // its contact's counts; of a named wheel also its final state.
  nlohmann::json wheel_results(const WheelRun& w, const std::vector<SurfaceNodeState>& surface) {
    nlohmann::json peaks = nlohmann::json::object();
    w.peaks.add_results(peaks);
    add_rut(w, surface, peaks);
    add_bottom_settlement(w, peaks);
    w.measures.add_results(peaks);
    for (const std::string& warning : {hourglass_load_warning(peaks), edge_penetration_warning(peaks)})
      if (!warning.empty()) out.warnings.push_back(w.about(warning));
    // projection_work: work of keeping contact nodes on the rim against the soil forces
    // (docs/model.md 5.2), J/m: a measure of the kinematic drift, not part of the energy balance.
    const SoilContactInterface& c = *w.wheel->contact;
    peaks["unsettled_stick_slip_steps"] = c.unsettled_steps();
    peaks["projection_work"] = c.energies().projection;
    if (w.wheel->instance().named()) {
      peaks["shared_contact_nodes"] = c.shared_nodes();
      if (c.shared_nodes() > 0)
        out.warnings.push_back(w.about(
            "a surface node it held was held by another wheel too (" + std::to_string(c.shared_nodes()) +
            " node evaluations): wheels whose contact patches meet are outside the model (docs/model.md 5.6)"));
      add_final_wheel_state(outputs->last_record(), w.prefix(), peaks["final"]);
    }
    return peaks;
  }

  void finish() {
    if (const HistoryRecord* row = outputs->finish(sim.time())) track_row(*row);
    out.steps = sim.steps_;
    out.end_time = sim.time();
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    SummaryParts parts;
    parts.title = sim.scenario_.title;
    parts.inputs = sim.scenario_.inputs;
    parts.derived = sim.derived();
    parts.peaks = nlohmann::json::object();
    const std::vector<SurfaceNodeState> surface = surface_state(*sim.soil_);
    write_surface_csv(out.directory / "surface.csv", surface);
    // One unnamed wheel: its results at the top of `results`; named wheels: under results.wheels.
    parts.named_wheels = named_wheels();
    for (const WheelRun& w : wheels) {
      nlohmann::json r = wheel_results(w, surface);
      if (parts.named_wheels) {
        parts.peaks["wheels"][w.wheel->instance().name()] = std::move(r);
        continue;
      }
      parts.peaks.update(r);
    }
    parts.last = &outputs->last_record();
    parts.initial_kinetic = initial_kinetic;
    parts.max_strain_energy = results.max_strain_energy;
    parts.max_stored_elastic_energy = results.max_stored_elastic_energy;
    const std::string hourglass = hourglass_warning(
        hourglass_energy_ratio(outputs->last_record(), results.max_strain_energy), sim.scenario_.inputs);
    if (!hourglass.empty()) out.warnings.push_back(hourglass);
    if (const std::string degraded = quality.warning(); !degraded.empty()) out.warnings.push_back(degraded);
    quality.add_results(parts.peaks);
    nlohmann::json warnings = sim.scenario_.warnings;
    for (const auto& w : out.warnings) warnings.push_back(w);
    parts.run = {
        out.status,
        out.end_reason,
        out.steps,
        out.end_time,
        out.wall_seconds,
        threads,
        double(sim.soil_->element_updates() - updates_start) / std::max(out.wall_seconds, 1e-9),
        warnings,
        std::filesystem::absolute(out.directory).lexically_normal().string(),
        quality.degraded() ? "degraded" : "good"};
    write_summary(out.directory, make_summary(parts));
  }
};

RunOutcome Simulation::run(const RunOptions& options) {
  Run r(*this, options);
  r.open();
  if (r.out.already_completed) return r.out;
  r.advance();
  r.finish();
  return r.out;
}

}  // namespace wheelsoil
