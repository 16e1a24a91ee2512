#pragma once
// Field snapshots for ParaView (model.md 10): fields/field_NNNN.vtu on the current (deformed) grid
// with displacement, velocity, acceleration, contact_state (0 none, 1 stick, 2 slip; surface
// nodes), initial_position (point data) and stress, strain (symmetric tensors xx yy zz xy yz xz),
// density, pressure (cell data); fields.pvd, the time collection, rewritten after each snapshot.
// Every file is written atomically. The numbers are raw (appended) or base64 (output.vtk_encoding).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "output/vtu_writer.hpp"
#include "solver/soil_model.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

class FieldSnapshotWriter {
 public:
  // `encoding`: raw or binary (base64), vtu_writer.hpp.
  FieldSnapshotWriter(std::filesystem::path run_directory, VtuEncoding encoding);
  void write(double time, const SoilModel& soil, const SoilContactInterface* contact);
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void restore(std::vector<std::pair<double, std::string>> entries) {
    entries_ = std::move(entries);
  }

 private:
  void fill_point_arrays(const SoilModel& soil, const SoilContactInterface* contact);
  void fill_cell_arrays(const SoilModel& soil);

  std::filesystem::path directory_;
  VtuEncoding encoding_;
  std::vector<std::pair<double, std::string>> entries_;
  std::string cells_;  // make_vtu_cells of the soil's mesh, made at the first snapshot
  // The arrays and the text of a snapshot, kept from one snapshot to the next: their memory is
  // allocated once, not again for each snapshot of megabytes.
  std::vector<double> x_, y_;
  std::vector<VtuArray> points_, cells_data_;
  VtuText text_;
};

}  // namespace wheelsoil
