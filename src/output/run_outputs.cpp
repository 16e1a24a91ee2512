#include "output/run_outputs.hpp"

#include <algorithm>

namespace wheelsoil {

namespace {

// Snapshot times, ascending: the given list and every snapshot_every up to the end time.
std::vector<double> snapshot_schedule(const OutputParameters& o, double end_time) {
  std::vector<double> times = o.snapshot_times;
  if (o.snapshot_every)
    for (double ts = *o.snapshot_every; ts <= end_time * (1.0 + 1e-12); ts += *o.snapshot_every) times.push_back(ts);
  std::sort(times.begin(), times.end());
  return times;
}

}  // namespace

RunOutputs::RunOutputs(const std::filesystem::path& dir, const OutputParameters& o, double end_time, double time,
                       const SoilSystem& system, std::vector<const SoilContactInterface*> contacts,
                       const OutputPositions* restart)
    : output_(o),
      system_(system),
      contacts_(std::move(contacts)),
      snapshot_times_(snapshot_schedule(o, end_time)),
      probes_(system.soil(), o.probes) {
  const OutputPositions start = restart ? *restart : OutputPositions{};
  next_snapshot_ = start.next_snapshot;
  probes_.open(dir / "probes.csv", start.probes);
  make_history_record(time, system_, record_);
  // With named wheels ([[wheels]]) contacts.csv names each row's wheel in a column `body`.
  const bool named = !contacts_.empty() && contacts_.front()->body().instance().named();
  history_.open(dir / "history.csv", history_header(record_),
                contacts_.empty() ? std::filesystem::path() : dir / "contacts.csv", start.history, start.contacts,
                named);
  if (o.vtk) {
    const bool base64 = o.vtk_encoding == OutputParameters::VtkEncoding::base64;
    fields_.emplace(dir, base64 ? VtuEncoding::binary : VtuEncoding::raw);
    fields_->restore(start.field_entries);
  }
}

void RunOutputs::write_row(double time) {
  make_history_record(time, system_, record_);
  history_.write(record_);
}

const HistoryRecord& RunOutputs::write_initial(double time) {
  write_row(time);
  probes_.write(system_.soil(), time);
  if (fields_) fields_->write(time, system_.soil(), contacts_);
  return record_;
}

bool RunOutputs::snapshot_due(double time) const {
  return next_snapshot_ < snapshot_times_.size() && time >= snapshot_times_[next_snapshot_] * (1.0 - 1e-12);
}

const HistoryRecord* RunOutputs::write_history(long long step, double time) {
  if (step % output_.history_every != 0 && !snapshot_due(time)) return nullptr;
  write_row(time);
  probes_.write(system_.soil(), time);
  return &record_;
}

void RunOutputs::write_snapshots(double time) {
  if (!snapshot_due(time)) return;
  write_contacts(time);
  if (fields_) fields_->write(time, system_.soil(), contacts_);
  while (snapshot_due(time)) ++next_snapshot_;
}

const HistoryRecord* RunOutputs::finish(double time) {
  const HistoryRecord* row = nullptr;
  if (record_.time() != time) {
    write_row(time);
    row = &record_;
  }
  write_contacts(time);
  if (fields_ && (fields_->entries().empty() || fields_->entries().back().first != time))
    fields_->write(time, system_.soil(), contacts_);
  history_.flush();
  probes_.flush();
  return row;
}

void RunOutputs::write_contacts(double time) {
  for (const SoilContactInterface* c : contacts_) history_.write_contacts(time, *c);
}

OutputPositions RunOutputs::positions() {
  OutputPositions p;
  p.history = history_.history_position();
  p.contacts = history_.contacts_position();
  p.probes = probes_.position();
  p.next_snapshot = next_snapshot_;
  if (fields_) p.field_entries = fields_->entries();
  return p;
}

}  // namespace wheelsoil
