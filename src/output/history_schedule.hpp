#pragma once
// When a run makes a history row and a snapshot (model.md 12): a row every output.history_every
// steps and at each snapshot time; the snapshots (fields, contacts) at the snapshot times, the
// given list and every output.snapshot_every up to the end time. The run with files
// (output/run_outputs.hpp) and a run stepped through the API (run/stepped_run.hpp) follow the
// same schedule, so that their rows are the same.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "scenario/scenario.hpp"

namespace wheelsoil {

class HistorySchedule {
 public:
  HistorySchedule(const OutputParameters& o, double end_time) : every_(o.history_every), times_(o.snapshot_times) {
    if (o.snapshot_every)
      for (double ts = *o.snapshot_every; ts <= end_time * (1.0 + 1e-12); ts += *o.snapshot_every) times_.push_back(ts);
    std::sort(times_.begin(), times_.end());
  }
  // Whether a snapshot time has been reached at `time` and not yet taken.
  bool snapshot_due(double time) const {
    return next_ < times_.size() && time >= times_[next_] * (1.0 - 1e-12);
  }
  // Whether step `step`, which ends at `time`, makes a history row.
  bool row_due(long long step, double time) const { return step % every_ == 0 || snapshot_due(time); }
  // The snapshot of `time` is taken (every snapshot time it reached).
  void take_snapshots(double time) {
    while (snapshot_due(time)) ++next_;
  }
  // The snapshots taken so far (checkpoints keep it).
  std::size_t next_snapshot() const { return next_; }
  void set_next_snapshot(std::size_t next) { next_ = next; }

 private:
  long long every_;
  std::vector<double> times_;
  std::size_t next_ = 0;
};

}  // namespace wheelsoil
