#include "output/run_outputs.hpp"

namespace wheelsoil {

RunOutputs::RunOutputs(const std::filesystem::path& dir, const OutputParameters& o, double end_time, double time,
                       const SoilSystem& system, std::vector<const SoilContactInterface*> contacts,
                       const OutputPositions* restart)
    : system_(system),
      contacts_(std::move(contacts)),
      schedule_(o, end_time),
      probes_(system.soil(), o.probes) {
  const OutputPositions start = restart ? *restart : OutputPositions{};
  schedule_.set_next_snapshot(start.next_snapshot);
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

const HistoryRecord* RunOutputs::write_history(long long step, double time) {
  if (!schedule_.row_due(step, time)) return nullptr;
  write_row(time);
  probes_.write(system_.soil(), time);
  return &record_;
}

void RunOutputs::write_snapshots(double time) {
  if (!schedule_.snapshot_due(time)) return;
  write_contacts(time);
  if (fields_) fields_->write(time, system_.soil(), contacts_);
  schedule_.take_snapshots(time);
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
  p.next_snapshot = schedule_.next_snapshot();
  if (fields_) p.field_entries = fields_->entries();
  return p;
}

}  // namespace wheelsoil
