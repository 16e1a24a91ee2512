#include "run/stepped_run.hpp"

#include <omp.h>

#include <stdexcept>

#include "output/history.hpp"
#include "output/surface_rut.hpp"
#include "run/thread_count.hpp"
#include "wheelsoil/version.hpp"

namespace wheelsoil {

void HistoryColumns::add(const HistoryRecord& row) {
  const std::vector<HistoryColumn>& columns = row.columns();
  if (names.empty()) {
    names.push_back("time");
    for (const HistoryColumn& c : columns) names.push_back(c.full_name());
    values.resize(names.size());
  }
  if (columns.size() + 1 != names.size())
    throw std::logic_error("a history row of " + std::to_string(columns.size() + 1) + " columns after rows of " +
                           std::to_string(names.size()));
  values[0].push_back(row.time());
  for (std::size_t k = 0; k < columns.size(); ++k) values[k + 1].push_back(columns[k].value);
}

SteppedRun::SteppedRun(Simulation& simulation, int threads)
    : sim_(simulation),
      threads_(threads > 0 ? threads : default_thread_count(simulation.soil().element_count(), kAvailableThreads)),
      schedule_(simulation.scenario().output, simulation.scenario().solver.end_time),
      recorder_(simulation),
      initial_kinetic_(simulation.kinetic_energy()),
      guards_(GuardLimits{}, simulation.initial_stable_dt(), initial_kinetic_),
      updates_start_(simulation.soil().element_updates()),
      contacts_(simulation.contacts()) {
  const HistoryRecord first = sim_.history_record();
  recorder_.start(first);
  record(first);
}

void SteppedRun::record(const HistoryRecord& row) {
  history_.add(row);
  recorder_.add(row);
}

std::optional<std::string> SteppedRun::stop_reason() const {
  if (stopped_) return stopped_;
  return sim_.stop_reason();
}

long long SteppedRun::advance(long long max_steps, double until, const std::function<bool()>& interrupted) {
  // The thread count is the calling thread's (OpenMP's is per thread): set for every call, which
  // may come from another thread than the last.
  omp_set_num_threads(threads_);
  const auto start = std::chrono::steady_clock::now();
  long long taken = 0;
  try {
    while (taken < max_steps && sim_.time() < until && !stop_reason() && !(interrupted && interrupted())) {
      sim_.step();
      ++taken;
      if (schedule_.row_due(sim_.steps(), sim_.time())) {
        // The row in the record kept for it (its capacity stays: no allocation but the columns' growth).
        make_history_record(sim_.time(), sim_.system(), row_);
        record(row_);
        if (const auto reason = guards_.check(sim_.steps(), row_, sim_.soil(), sim_.integrator(), contacts_))
          stopped_ = "stopped: " + *reason, stopped_why_ = "stopped by a run guard";
      }
      schedule_.take_snapshots(sim_.time());
    }
  } catch (const InvertedElementError& e) {
    stopped_ = "stopped: " + std::string(e.what()) + " at step " + std::to_string(sim_.steps() + 1) +
               ", t = " + std::to_string(sim_.time()) + " s";
    stopped_why_ = "stopped by an inverted element";
    close_history();
    const double xc = 0.25 * (e.corners.x[0] + e.corners.x[1] + e.corners.x[2] + e.corners.x[3]);
    recorder_.inverted(e.element, e.i, e.j, xc);
    stepping_ += std::chrono::steady_clock::now() - start;
    throw;
  }
  if (stop_reason()) close_history();
  stepping_ += std::chrono::steady_clock::now() - start;
  return taken;
}

// A run that can go no further closes its history with the state it ended in, as the run with
// files does (RunOutputs::finish).
void SteppedRun::close_history() {
  if (history_.values.front().back() != sim_.time()) record(sim_.history_record());
}

nlohmann::json SteppedRun::summary() const {
  const HistoryRecord now = sim_.history_record();
  std::vector<std::string> warnings;
  SummaryParts parts = recorder_.summary_parts(now, sim_.surface_state(), initial_kinetic_, warnings);
  const double wall = std::chrono::duration<double>(stepping_).count();
  const std::optional<std::string> reason = stop_reason();
  nlohmann::json all = sim_.scenario().warnings;
  for (const std::string& w : warnings) all.push_back(w);
  parts.run = {stopped_ ? *stopped_ : reason ? "completed" : "running",
               stopped_ ? stopped_why_ : reason ? *reason : "",
               sim_.steps(),
               sim_.time(),
               wall,
               threads_,
               double(sim_.soil().element_updates() - updates_start_) / std::max(wall, 1e-9),
               all,
               "",
               parts.run.mesh_quality};
  return make_summary(parts);
}

}  // namespace wheelsoil
