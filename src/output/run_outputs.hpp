#pragma once
// The files a run writes while it advances: history.csv (every output.history_every steps and at
// each snapshot time), probes.csv, contacts.csv and the field snapshots at the snapshot times, and
// at the end the last state. Knows nothing of the time loop: the run tells it where it is.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "output/field_snapshots.hpp"
#include "output/history.hpp"
#include "output/history_schedule.hpp"
#include "output/probes.hpp"
#include "scenario/scenario.hpp"
#include "solver/soil_system.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

// Where the outputs stand (for a checkpoint and the restart that continues from it).
struct OutputPositions {
  long history = -1, contacts = -1, probes = -1;  // file sizes; -1: start anew
  std::size_t next_snapshot = 0;
  std::vector<std::pair<double, std::string>> field_entries;
};

class RunOutputs {
 public:
  // Opens the files in `directory` (anew, or where `restart` left them) for the system's state at
  // `time`.
  RunOutputs(const std::filesystem::path& directory, const OutputParameters& output, double end_time, double time,
             const SoilSystem& system, std::vector<const SoilContactInterface*> contacts,
             const OutputPositions* restart);
  // The first row, probes and snapshot, at the start of a run that is not a restart.
  const HistoryRecord& write_initial(double time);
  // After step `step`: the history row and the probes when due (every history_every steps or at a
  // snapshot time); the row written, if any.
  const HistoryRecord* write_history(long long step, double time);
  // The contacts and the field snapshot when a snapshot time is reached.
  void write_snapshots(double time);
  // The last state closes the history, the contacts and the field snapshots; everything is
  // flushed. Also after a failure: the state the run stopped in. The closing row, if one was due.
  const HistoryRecord* finish(double time);
  OutputPositions positions();
  const HistoryRecord& last_record() const { return record_; }

 private:
  void write_row(double time);
  void write_contacts(double time);  // every wheel's, in order

  const SoilSystem& system_;
  std::vector<const SoilContactInterface*> contacts_;  // every wheel's
  HistorySchedule schedule_;
  HistoryRecord record_;
  HistoryWriter history_;
  ProbeWriter probes_;
  std::optional<FieldSnapshotWriter> fields_;
};

}  // namespace wheelsoil
