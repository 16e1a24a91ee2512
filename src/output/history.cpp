#include "output/history.hpp"

#include <stdexcept>

namespace wheelsoil {

double HistoryRow::energy_residual(double initial_kinetic) const {
  const double accounted = ke_soil + ke_wheel + strain_energy + energy_boundary + energy_damping +
                           energy_friction + energy_impact + energy_hourglass;
  return work_external + initial_kinetic - accounted;
}

HistoryRow make_history_row(double time, const SoilModel& soil, const WheelSoilContact* wheel) {
  HistoryRow h;
  h.time = time;
  const SoilEnergies& e = soil.energies();
  h.ke_soil = soil.kinetic_energy_after_update();
  h.strain_energy = e.internal_work;
  h.work_external = soil.constant_force_work() + e.surface_load_work;
  h.energy_boundary = e.boundary;
  h.energy_damping = e.damping;
  h.energy_hourglass = e.hourglass;
  if (!wheel) return h;
  const WheelObservables& o = wheel->observables();
  const double load = wheel->load_y_per_width();
  h.x_w = wheel->x(), h.y_w = wheel->y(), h.vx_w = wheel->vx(), h.vy_w = wheel->vy();
  h.omega = wheel->omega(), h.alpha = wheel->alpha();
  h.drag = o.drag;
  h.drag_total = o.drag * wheel->width();
  h.drag_ratio = load != 0.0 ? o.drag / load : HistoryRow::nan;
  h.sinkage = o.sinkage;
  h.sinkage_ratio = o.sinkage / wheel->radius();
  h.thrust = o.thrust;
  h.rolling_resistance = o.rolling_resistance;
  // DBP = -P_x (SPEC 5.1): the applied axle force plus, in towed or driven motion, the reaction
  // that keeps v_x prescribed.
  h.drawbar_pull = -(wheel->load_x_per_width() + o.constraint[0]);
  h.slip = wheel->slip();
  h.contact_first = o.first_node, h.contact_last = o.last_node;
  h.angle_first = o.first_angle, h.angle_last = o.last_angle;
  h.n_contact = o.n_contact, h.n_stick = o.n_stick, h.n_slip = o.n_slip;
  h.ke_wheel = wheel->kinetic_energy_after_update();
  h.work_external += wheel->external_work() + wheel->energies().constraint_work;
  h.energy_friction = wheel->energies().friction;
  h.energy_impact = wheel->energies().impact;
  return h;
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

void HistoryWriter::open(const std::filesystem::path& history_file, const std::filesystem::path& contacts_file,
                         long history_offset, long contacts_offset) {
  history_ = open_csv(history_file, kHistoryHeader, history_offset);
  if (!contacts_file.empty()) contacts_ = open_csv(contacts_file, kContactsHeader, contacts_offset);
}

long HistoryWriter::history_position() { return position_of(history_); }
long HistoryWriter::contacts_position() { return position_of(contacts_); }

void HistoryWriter::write(const HistoryRow& h) {
  if (!history_) return;
  std::fprintf(history_,
               "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%.9g,%.9g,%d,%d,%d,"
               "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
               h.time, h.x_w, h.y_w, h.vx_w, h.vy_w, h.omega, h.alpha, h.drag, h.drag_total, h.drag_ratio,
               h.sinkage, h.sinkage_ratio, h.thrust, h.rolling_resistance, h.drawbar_pull, h.slip,
               h.contact_first, h.contact_last, h.angle_first, h.angle_last, h.n_contact, h.n_stick, h.n_slip,
               h.ke_soil, h.ke_wheel, h.strain_energy, h.work_external, h.energy_boundary, h.energy_damping,
               h.energy_friction, h.energy_impact, h.energy_hourglass);
}

void HistoryWriter::write_contacts(double time, const WheelSoilContact& wheel) {
  if (!contacts_) return;
  const double load = wheel.load_y_per_width();
  for (const ContactNodeReport& c : wheel.contact_nodes())
    std::fprintf(contacts_, "%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s\n", time, c.i, c.x, c.y, c.angle_deg,
                 c.normal_force, c.tangential_force, c.normal_force / load, c.tangential_force / load,
                 c.state == ContactState::stick ? "stick" : "slip");
}

void HistoryWriter::flush() {
  if (history_) std::fflush(history_);
  if (contacts_) std::fflush(contacts_);
}

}  // namespace wheelsoil
