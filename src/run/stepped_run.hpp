#pragma once
// A run that its caller steps (the Python API, docs/python.md): the steps of a Simulation with
// the history rows of a run with files (the same schedule, output/history_schedule.hpp), kept in
// memory as columns, the run guards of a run with files and its results (run/run_recorder.hpp),
// without writing a file. The rows are those of history.csv, value for value.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/history_schedule.hpp"
#include "run/run_guards.hpp"
#include "run/run_recorder.hpp"
#include "run/simulation.hpp"

namespace wheelsoil {

// The history rows of a run, column by column: names as in history.csv, one value a row.
struct HistoryColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[column][row]
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
  // Appends a row; throws std::logic_error for a row whose columns are not the first row's.
  void add(const HistoryRecord& row);
};

class SteppedRun {
 public:
  // Takes the simulation's current state as the first row. `threads`: those of the soil's step
  // (0: the run's default, run/thread_count.hpp).
  SteppedRun(Simulation& simulation, int threads);

  // Steps until `max_steps` steps are taken, the time reaches `until`, the run cannot go on
  // (stop_reason) or `interrupted` (asked before every step, may be empty) says true; the steps
  // taken. An inverted element stops the run (stop_reason) and is thrown again
  // (InvertedElementError).
  long long advance(long long max_steps, double until, const std::function<bool()>& interrupted);
  // Why the run cannot take another step: the simulation's end (end time, max_steps, a wheel at
  // an end of the domain), a run guard's reason or an inverted element ("stopped: ..."); nothing
  // while it can.
  std::optional<std::string> stop_reason() const;
  const HistoryColumns& history() const { return history_; }
  // summary.json of the run so far (its `run` without a directory), made from the current state.
  nlohmann::json summary() const;
  int threads() const { return threads_; }

 private:
  void record(const HistoryRecord& row);
  void close_history();

  Simulation& sim_;
  int threads_;
  HistorySchedule schedule_;
  RunRecorder recorder_;
  HistoryColumns history_;
  double initial_kinetic_;
  RunGuards guards_;
  std::optional<std::string> stopped_;  // "stopped: <reason>" once a guard or an inversion stopped it
  std::string stopped_why_;             // its end_reason
  std::uint64_t updates_start_;
  std::chrono::steady_clock::duration stepping_{};
  std::vector<const SoilContactInterface*> contacts_;  // every wheel's, for the guards
  HistoryRecord row_;                                  // the latest row, reused
};

}  // namespace wheelsoil
