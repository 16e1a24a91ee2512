#pragma once
// Time histories: history.csv with the columns of SPEC 12 (SI, per unit width unless `_total`)
// and contacts.csv, one row per contact node at each snapshot time and at the end of the run.
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

#include "wheel/wheel_soil_contact.hpp"

namespace wheelsoil {

// One row of history.csv. Wheel quantities are NaN in a soil-only run. The energy columns are the
// discrete works of the forces through the velocity update that follows the row's evaluation, and
// the kinetic energies are those after that update (half a step after `time` in central
// difference), so that the balance is the scheme's own energy statement.
struct HistoryRow {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double time = 0.0;
  double x_w = nan, y_w = nan, vx_w = nan, vy_w = nan, omega = nan, alpha = nan;
  double drag = nan, drag_total = nan, drag_ratio = nan, sinkage = nan, sinkage_ratio = nan;
  double thrust = nan, rolling_resistance = nan, drawbar_pull = nan, slip = nan;
  int contact_first = -1, contact_last = -1;
  double angle_first = nan, angle_last = nan;
  int n_contact = 0, n_stick = 0, n_slip = 0;
  double ke_soil = 0.0, ke_wheel = 0.0, strain_energy = 0.0, work_external = 0.0;
  double energy_boundary = 0.0, energy_damping = 0.0, energy_friction = 0.0, energy_impact = 0.0;
  double energy_hourglass = 0.0;

  // Energy supplied minus energy accounted for: (work_external + ke_0) - (kinetic + strain +
  // dissipated). `initial_kinetic` is the kinetic energy at t = 0.
  double energy_residual(double initial_kinetic) const;
};

// The row of the current state.
HistoryRow make_history_row(double time, const SoilModel& soil, const WheelSoilContact* wheel);

class HistoryWriter {
 public:
  HistoryWriter() = default;
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  // Creates the files with their headers; with offsets >= 0 (a restart) truncates existing files to
  // those sizes and appends.
  void open(const std::filesystem::path& history_file, const std::filesystem::path& contacts_file,
            long history_offset = -1, long contacts_offset = -1);
  // Sizes of the files after a flush (for checkpoints); -1 for a file not written.
  long history_position();
  long contacts_position();
  void write(const HistoryRow& row);
  void write_contacts(double time, const WheelSoilContact& wheel);
  void flush();

 private:
  std::FILE* history_ = nullptr;
  std::FILE* contacts_ = nullptr;
};

// Opens a CSV file: new with `header`, or (offset >= 0) truncated to `offset` bytes for appending.
std::FILE* open_csv(const std::filesystem::path& file, const char* header, long offset);

inline constexpr const char* kHistoryHeader =
    "time,x_w,y_w,vx_w,vy_w,omega,alpha,drag,drag_total,drag_ratio,sinkage,sinkage_ratio,thrust,"
    "rolling_resistance,drawbar_pull,slip,contact_first,contact_last,angle_first,angle_last,n_contact,"
    "n_stick,n_slip,ke_soil,ke_wheel,strain_energy,work_external,energy_boundary,energy_damping,"
    "energy_friction,energy_impact,energy_hourglass";
inline constexpr const char* kContactsHeader =
    "time,node,x,y,angle,normal_force,tangential_force,normal_ratio,tangential_ratio,state";

}  // namespace wheelsoil
