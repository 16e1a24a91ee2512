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
  // The bottom's settlement under the wheel's path, from the wheel's x at t = 0, one sample a
  // history row; the wheel's peak sinkage (output/bottom_settlement.hpp).
  double x_start = 0.0;
  BottomSettlementHistory bottom;
  MeshQualityTracker quality;
  std::optional<WheelMeasures> wheel_measures;  // a run with a wheel (output/wheel_measures.hpp)

  Run(Simulation& s, const RunOptions& o) : sim(s), options(o) {
    if (!sim.wheel_) return;
    const Scenario& sc = sim.scenario_;
    const double gear_weight = sc.wheel.motion == WheelMotion::gear
                                   ? (sc.gear.sprung_mass + sc.wheel.mass) * sim.soil_->settings().gravity
                                   : 0.0;
    wheel_measures.emplace(sim.wheel_->load_y_per_width(), gear_weight, sim.wheel_->width());
  }

  // Loop state beside the simulation's own, in checkpoint order.
  void visit_progress(Archive& a) {
    a.value("run.initial_kinetic", initial_kinetic);
    a.value("run.checkpoints", checkpoints);
    results.visit(a);
    a.value("run.history_offset", restart_positions.history);
    a.value("run.contacts_offset", restart_positions.contacts);
    a.value("run.probes_offset", restart_positions.probes);
    a.value("run.next_snapshot", restart_positions.next_snapshot);
    a.value("run.x_start", x_start);
    a.array("run.bottom_time", bottom.time, true);
    a.array("run.bottom_settlement", bottom.settlement, true);
    quality.visit(a);
    if (wheel_measures) wheel_measures->visit(a);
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
                    sim.contact_.get(), options.restart ? &restart_positions : nullptr);
    wall_start = std::chrono::steady_clock::now();
    updates_start = sim.soil_->element_updates();
    out.status = "completed";
    if (!options.restart) {
      initial_kinetic = sim.kinetic_energy();
      const HistoryRecord& first = outputs->write_initial(sim.time());
      results.add(first);
      if (sim.contact_) x_start = first.value("x_w");
      track_row(first);
    }
    guards.emplace(GuardLimits{}, sim.initial_stable_dt_, initial_kinetic);
  }

  // The outputs of the step just taken; false when a run guard stops the run.
  bool write_step_outputs() {
    const double t = sim.time();
    if (const HistoryRecord* row = outputs->write_history(sim.steps_, t)) {
      results.add(*row);
      track_row(*row);
      if (const auto reason = guards->check(sim.steps_, *row, *sim.soil_, *sim.integrator_, sim.contact_.get())) {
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
      quality.inverted(sim.time(), e.element, e.i, e.j, xc, wheel_x());
    }
    progress.finish();
  }

  // ", the wheel's centre 0.12 m ahead of it (x = 1.93 m)": where the wheel was, for a run with one.
  std::string wheel_relative_to(const InvertedElementError& e) const {
    if (!sim.wheel_) return "";
    const double xc = 0.25 * (e.corners.x[0] + e.corners.x[1] + e.corners.x[2] + e.corners.x[3]);
    const double yc = 0.25 * (e.corners.y[0] + e.corners.y[1] + e.corners.y[2] + e.corners.y[3]);
    const double dx = sim.wheel_->x() - xc, dy = yc - (sim.wheel_->y() + sim.wheel_->radius());
    char text[200];
    std::snprintf(text, sizeof text, ", the wheel's centre %.3g m %s the element's centroid and its lowest point %.3g m %s it",
                  std::abs(dx), dx >= 0.0 ? "ahead of" : "behind", std::abs(dy), dy >= 0.0 ? "above" : "below");
    return text;
  }

  // The wheel centre's x, for a run with a wheel.
  std::optional<double> wheel_x() const {
    return sim.wheel_ ? std::optional<double>(sim.wheel_->x()) : std::nullopt;
  }

  // What a history row adds to the run's measures: any run, the mesh's shape quality (model.md
  // 2.9); a wheel's, its measures (10.1) and the bottom's settlement under the path so far.
  void track_row(const HistoryRecord& row) {
    quality.observe(row.time(), *sim.soil_, wheel_x());
    if (!wheel_measures) return;
    wheel_measures->add(row);
    bottom.add(row.time(), bottom_settlement(*sim.soil_, x_start, row.value("x_w")));
  }

  // results.bottom_settlement at the end, and the warning of a bottom still sinking.
  void add_bottom_settlement(nlohmann::json& peaks) {
    if (!sim.contact_) return;
    peaks["bottom_settlement"] = bottom_settlement(*sim.soil_, x_start, outputs->last_record().value("x_w"));
    const std::optional<double> rate = bottom.final_rate();
    peaks["bottom_settlement_rate"] = rate ? nlohmann::json(*rate) : nlohmann::json(nullptr);
    if (!rate) return;
    const std::string w =
        bottom_drift_warning(*rate, sim.time(), wheel_measures->peak_sinkage(), sim.soil_->has_firm_base());
    if (!w.empty()) out.warnings.push_back(w);
  }

  // surface.csv, and results.rut_depth of a wheel that touched down (output/surface_rut.hpp).
  void add_surface_and_rut(nlohmann::json& peaks) {
    const std::vector<SurfaceNodeState> surface = surface_state(*sim.soil_);
    write_surface_csv(out.directory / "surface.csv", surface);
    const SoilContactInterface* c = sim.contact_.get();
    if (!c || !results.touched_down) return;
    double rear = outputs->last_record().value("x_w"), front = rear;
    const std::vector<ContactNodeReport>& nodes = c->contact_nodes();
    if (!nodes.empty()) rear = front = nodes.front().x;
    for (const ContactNodeReport& n : nodes) rear = std::min(rear, n.x), front = std::max(front, n.x);
    const std::optional<RutMeasure> rut = measure_rut(surface, results.x_touchdown, rear, front - rear);
    peaks["rut_depth"] = rut ? nlohmann::json(rut->depth) : nlohmann::json(nullptr);
    if (rut) peaks["rut_stretch"] = {rut->x_from, rut->x_to};
    if (!rut) peaks["rut_depth_missing"] = rut_missing_reason(results.x_touchdown, rear, front - rear);
    peaks["rut_kind"] = rut_kind(sim.soil_->constitutive_model().plastic_state() != nullptr);
  }

  void finish() {
    if (const HistoryRecord* row = outputs->finish(sim.time())) {
      results.add(*row);
      track_row(*row);
    }
    out.steps = sim.steps_;
    out.end_time = sim.time();
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    SummaryParts parts;
    parts.title = sim.scenario_.title;
    parts.inputs = sim.scenario_.inputs;
    parts.derived = sim.derived();
    parts.peaks = results.to_json();
    add_surface_and_rut(parts.peaks);
    add_bottom_settlement(parts.peaks);
    if (wheel_measures) {
      wheel_measures->add_results(parts.peaks);
      if (const std::string w = hourglass_load_warning(parts.peaks); !w.empty()) out.warnings.push_back(w);
      if (const std::string w = edge_penetration_warning(parts.peaks); !w.empty()) out.warnings.push_back(w);
    }
    if (const SoilContactInterface* c = sim.contact_.get())
      // projection_work: work of keeping contact nodes on the rim against the soil forces
      // (docs/model.md 5.2), J/m: a measure of the kinematic drift, not part of the energy balance.
      parts.contact = {{"unsettled_stick_slip_steps", c->unsettled_steps()},
                       {"projection_work", c->energies().projection}};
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
