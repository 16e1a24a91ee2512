#pragma once
// Time histories: history.csv, one row per history step with the columns of every part of the
// system that exists (docs/model.md 12: SI, per unit width unless `_total`), and contacts.csv,
// one row per contact node at each snapshot time and at the end of the run.
//
// The energy columns are the discrete works of the forces through the velocity update that
// follows the row's evaluation, and the kinetic energies are those after that update (half a step
// after `time` in central difference), so that the balance is the scheme's own energy statement.
#include <cstdio>
#include <filesystem>
#include <string>

#include "solver/history_record.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

// The record of the current state: time, the state columns of the bodies and couplings, then
// ke_soil and the bodies' kinetic energies, strain_energy, work_external (the sum over all
// parts), the soil's losses (energy_boundary, energy_damping), those of the bodies and couplings,
// and energy_hourglass. `record` keeps its capacity: no allocation once it has been filled.
void make_history_record(double time, const SoilSystem& system, HistoryRecord& record);
HistoryRecord make_history_record(double time, const SoilSystem& system);

// The CSV header of a record's columns.
std::string history_header(const HistoryRecord& record);

class HistoryWriter {
 public:
  HistoryWriter() = default;
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  // Creates the files with their headers; with offsets >= 0 (a restart) truncates existing files to
  // those sizes and appends. An empty contacts_file writes no contacts. `body_column`: contacts.csv
  // ends each row with the name of the wheel (kContactsBodyColumn; runs with named wheels).
  void open(const std::filesystem::path& history_file, const std::string& history_header,
            const std::filesystem::path& contacts_file, long history_offset = -1, long contacts_offset = -1,
            bool body_column = false);
  // Sizes of the files after a flush (for checkpoints); -1 for a file not written.
  long history_position();
  long contacts_position();
  void write(const HistoryRecord& record);
  void write_contacts(double time, const SoilContactInterface& contact);
  void flush();

 private:
  std::FILE* history_ = nullptr;
  std::FILE* contacts_ = nullptr;
  bool body_column_ = false;
  std::string row_;  // the text of a row (of the contacts of a snapshot), made before it is written
};

// Opens a CSV file: new with `header`, or (offset >= 0) truncated to `offset` bytes for appending.
std::FILE* open_csv(const std::filesystem::path& file, const char* header, long offset);

inline constexpr const char* kContactsHeader =
    "time,node,x,y,angle,normal_force,tangential_force,normal_ratio,tangential_ratio,state,edge";
inline constexpr const char* kContactsHeaderWithBody =
    "time,node,x,y,angle,normal_force,tangential_force,normal_ratio,tangential_ratio,state,edge,body";

}  // namespace wheelsoil
