#include "output/history.hpp"

#include <stdexcept>

#include "output/number_text.hpp"

namespace wheelsoil {

namespace {

// The soil's columns of a section.
void add_soil_history(HistorySection section, const SoilModel& soil, HistoryRecord& r) {
  const SoilEnergies& e = soil.energies();
  switch (section) {
    case HistorySection::state:
      // The runway x of a window that follows the wheel: its rear's reference x (model.md 2.11).
      if (soil.follows_wheel()) r.add("window_x", soil.mesh().x[0]);
      break;
    case HistorySection::kinetic: r.add("ke_soil", soil.kinetic_energy_after_update(), ColumnRole::kinetic); break;
    case HistorySection::internal:
      // The stress work less what plastic flow dissipated (model.md 12): stored and viscous.
      r.add("strain_energy", e.internal_work - soil.plastic_dissipation(), ColumnRole::internal);
      if (soil.has_firm_base()) r.add("energy_base", e.base, ColumnRole::internal);
      // The recoverable part of it, from the state at the last measurement (every
      // SoilModel::kQualityEvery-th evaluation, model.md 3.6); not part of the balance.
      r.add("stored_elastic_energy", soil.mesh_quality().elastic_stored);
      break;
    case HistorySection::losses:
      r.add("energy_boundary", e.boundary, ColumnRole::dissipated);
      r.add("energy_damping", e.damping, ColumnRole::dissipated);
      if (soil.constitutive_model().plastic_state())
        r.add("energy_plastic", soil.plastic_dissipation(), ColumnRole::dissipated);
      // What the remaps of an ALE soil took from the stored energies (model.md 2.10).
      if (soil.settings().mesh_motion == MeshMotion::ale) r.add("energy_remap", e.remap, ColumnRole::dissipated);
      // The kinetic energy the shifts of a window that follows the wheel took out (model.md 2.11).
      if (soil.follows_wheel()) r.add("energy_window", e.window, ColumnRole::dissipated);
      break;
    case HistorySection::late_losses:
      r.add("energy_hourglass", e.hourglass, ColumnRole::dissipated);
      // What the stiffness form's springs hold of it at the last measurement (every
      // SoilModel::kQualityEvery-th evaluation, model.md 2.7.2); not part of the balance.
      // The rest of the forces' work, which the springs do not hold: dissipated (or, where the
      // springs hold more than was done on them, negative).
      if (soil.hourglass_springs()) {
        r.add("hourglass_spring_energy", soil.mesh_quality().hourglass_stored);
        r.add("hourglass_dissipated_energy", e.hourglass - soil.mesh_quality().hourglass_stored);
      }
      break;
  }
}

void add_section(HistorySection section, const SoilSystem& system, HistoryRecord& r) {
  add_soil_history(section, system.soil(), r);
  if (section == HistorySection::late_losses) return;
  for (const Body* b : system.bodies()) {
    r.set_prefix(b->history_prefix());
    b->add_history(section, r);
  }
  for (const Coupling* c : system.couplings()) {
    r.set_prefix(c->history_prefix());
    c->add_history(section, r);
  }
  r.set_prefix("");
}

}  // namespace

void make_history_record(double time, const SoilSystem& system, HistoryRecord& r) {
  r.clear(time);
  add_section(HistorySection::state, system, r);
  add_section(HistorySection::kinetic, system, r);
  add_section(HistorySection::internal, system, r);
  const SoilModel& soil = system.soil();
  double work = soil.constant_force_work() + soil.energies().surface_load_work;
  for (const Body* b : system.bodies()) work += b->external_work();
  for (const Coupling* c : system.couplings()) work += c->external_work();
  r.add("work_external", work, ColumnRole::external_work);
  add_section(HistorySection::losses, system, r);
  add_section(HistorySection::late_losses, system, r);
}

HistoryRecord make_history_record(double time, const SoilSystem& system) {
  HistoryRecord r;
  make_history_record(time, system, r);
  return r;
}

std::string history_header(const HistoryRecord& record) {
  std::string header = "time";
  for (const HistoryColumn& c : record.columns()) header += "," + c.full_name();
  return header;
}

HistoryWriter::~HistoryWriter() {
  if (history_) std::fclose(history_);
  if (contacts_) std::fclose(contacts_);
}

std::FILE* open_csv(const std::filesystem::path& file, const char* header, long offset) {
  if (offset >= 0) {
    std::filesystem::resize_file(file, std::uintmax_t(offset));
    std::FILE* f = std::fopen(file.c_str(), "a");
    if (!f) throw std::runtime_error("cannot append to " + file.string());
    return f;
  }
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + file.string());
  std::fprintf(f, "%s\n", header);
  return f;
}

namespace {
long position_of(std::FILE* f) {
  if (!f) return -1;
  std::fflush(f);
  return std::ftell(f);
}
}  // namespace

void HistoryWriter::open(const std::filesystem::path& history_file, const std::string& header,
                         const std::filesystem::path& contacts_file, long history_offset, long contacts_offset,
                         bool body_column) {
  history_ = open_csv(history_file, header.c_str(), history_offset);
  body_column_ = body_column;
  if (!contacts_file.empty())
    contacts_ = open_csv(contacts_file, body_column ? kContactsHeaderWithBody : kContactsHeader, contacts_offset);
}

long HistoryWriter::history_position() { return position_of(history_); }
long HistoryWriter::contacts_position() { return position_of(contacts_); }

void HistoryWriter::write(const HistoryRecord& r) {
  if (!history_) return;
  row_.clear();  // keeps its capacity
  append_number(row_, r.time(), 9);
  for (const HistoryColumn& c : r.columns()) {
    row_ += ',';
    if (c.integer) append_number(row_, (long long)int(c.value));
    else append_number(row_, c.value, 9);
  }
  row_ += '\n';
  std::fwrite(row_.data(), 1, row_.size(), history_);
}

void HistoryWriter::write_contacts(double time, const SoilContactInterface& contact) {
  if (!contacts_) return;
  const double load = contact.body().reference_load_per_width();
  row_.clear();
  for (const ContactNodeReport& c : contact.contact_nodes()) {
    append_number(row_, time, 9);
    row_ += ',';
    append_number(row_, c.i);
    for (double v : {c.x, c.y, c.angle_deg, c.normal_force, c.tangential_force, c.normal_force / load,
                     c.tangential_force / load}) {
      row_ += ',';
      append_number(row_, v, 9);
    }
    row_ += c.state == ContactState::stick ? ",stick," : ",slip,";
    append_number(row_, c.edge, 9);
    if (body_column_) {
      row_ += ',';
      row_ += contact.body().instance().name();
    }
    row_ += '\n';
  }
  std::fwrite(row_.data(), 1, row_.size(), contacts_);
}

void HistoryWriter::flush() {
  if (history_) std::fflush(history_);
  if (contacts_) std::fflush(contacts_);
}

}  // namespace wheelsoil
