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
#include "run/run_recorder.hpp"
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
  OutputPositions restart_positions;
  std::optional<RunOutputs> outputs;
  std::optional<RunGuards> guards;
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
  std::uint64_t updates_start = 0;
  RunRecorder recorder;  // the results, from the history rows
  std::vector<const SoilContactInterface*> contacts;

  Run(Simulation& s, const RunOptions& o) : sim(s), options(o), recorder(s), contacts(s.contacts()) {}

  // A history row written: the results take it, and the caller (RunOptions::on_history_row).
  void take_row(const HistoryRecord& row) {
    recorder.add(row);
    if (options.on_history_row) options.on_history_row(row);
  }

  // Loop state beside the simulation's own, in checkpoint order.
  void visit_progress(Archive& a) {
    a.value("run.initial_kinetic", initial_kinetic);
    a.value("run.checkpoints", checkpoints);
    recorder.visit_peaks(a);
    a.value("run.history_offset", restart_positions.history);
    a.value("run.contacts_offset", restart_positions.contacts);
    a.value("run.probes_offset", restart_positions.probes);
    a.value("run.next_snapshot", restart_positions.next_snapshot);
    recorder.visit_quality(a);
    recorder.visit_wheels(a);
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
      recorder.start(first);
      take_row(first);
    }
    guards.emplace(GuardLimits{}, sim.initial_stable_dt_, initial_kinetic);
  }

  // The outputs of the step just taken; false when a run guard stops the run.
  bool write_step_outputs() {
    const double t = sim.time();
    if (const HistoryRecord* row = outputs->write_history(sim.steps_, t)) {
      take_row(*row);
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
    const char* caller_reason = options.stop_requested ? options.stop_requested() : nullptr;
    if (interrupt_requested() || caller_reason) {
      out.status = "interrupted";
      const std::string what = caller_reason ? std::string(caller_reason)
                                             : std::string("signal ") + (interrupt_signal() == SIGTERM ? "SIGTERM" : "SIGINT");
      out.end_reason = what + " at step " + std::to_string(sim.steps_) + ", t = " + std::to_string(t) + " s";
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
      recorder.inverted(e.element, e.i, e.j, xc);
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

  void finish() {
    if (const HistoryRecord* row = outputs->finish(sim.time())) take_row(*row);
    out.steps = sim.steps_;
    out.end_time = sim.time();
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const std::vector<SurfaceNodeState> surface = sim.surface_state();
    write_surface_csv(out.directory / "surface.csv", surface);
    SummaryParts parts = recorder.summary_parts(outputs->last_record(), surface, initial_kinetic, out.warnings);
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
        parts.run.mesh_quality};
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
