#pragma once
// Field snapshots for ParaView (model.md 10): fields/field_NNNN.vtu on the current (deformed) grid
// with displacement, velocity, acceleration, contact_state (0 none, 1 stick, 2 slip; surface
// nodes), initial_position (point data) and stress, strain (symmetric tensors xx yy zz xy yz xz),
// density, pressure (cell data); fields.pvd, the time collection, rewritten after each snapshot.
// Every file is written atomically. The numbers are raw (appended) or base64 (output.vtk_encoding).
// A raw snapshot streams the soil's arrays into its file through a room of 384 KiB
// (raw_vtu_stream.hpp): the writer holds no copy of the fields. A base64 one is made whole.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "output/raw_vtu_stream.hpp"
#include "output/vtu_writer.hpp"
#include "solver/soil_model.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

class FieldSnapshotWriter {
 public:
  // `encoding`: raw or binary (base64), vtu_writer.hpp.
  FieldSnapshotWriter(std::filesystem::path run_directory, VtuEncoding encoding);
  // `contacts`: every wheel's (none without a wheel).
  void write(double time, const SoilModel& soil, const std::vector<const SoilContactInterface*>& contacts);
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void restore(std::vector<std::pair<double, std::string>> entries) {
    entries_ = std::move(entries);
  }

 private:
  // The snapshot's arrays, as sources that read the soil and the contact when the file is made.
  void make_sources(const SoilModel& soil, const std::vector<const SoilContactInterface*>& contacts);

  std::filesystem::path directory_;
  VtuEncoding encoding_;
  std::vector<std::pair<double, std::string>> entries_;
  VtuArraySource points_;
  std::vector<VtuArraySource> point_sources_, cell_sources_;
  RawVtuRoom room_;  // raw: the chunk buffers of the stream
  // base64: the arrays, the cells (made at the first snapshot) and the text of a snapshot, kept
  // from one snapshot to the next (their memory is allocated once).
  std::vector<double> x_, y_;
  std::vector<VtuArray> point_arrays_, cell_arrays_;
  std::string cells_;
  VtuText text_;
};

}  // namespace wheelsoil
