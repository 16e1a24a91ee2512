#include "output/field_snapshots.hpp"

#include <algorithm>
#include <cstdio>

#include "material/plastic_state.hpp"
#include "output/output_files.hpp"
#include "output/raw_vtu_stream.hpp"
#include "output/vtu_writer.hpp"

namespace wheelsoil {

FieldSnapshotWriter::FieldSnapshotWriter(std::filesystem::path run_directory, VtuEncoding encoding)
    : directory_(std::move(run_directory)), encoding_(encoding) {
  std::filesystem::create_directories(directory_ / "fields");
}

namespace {

using Fill = std::function<void(std::size_t first, std::size_t count, double* out)>;

// A symmetric tensor of the plane-strain components xx, yy, zz (zero when null) and xy, as VTK
// orders six (xx yy zz xy yz xz), a tuple a cell.
Fill tensor_of(const double* xx, const double* yy, const double* zz, const double* xy) {
  return [xx, yy, zz, xy](std::size_t first, std::size_t count, double* out) {
    for (std::size_t e = first; e < first + count; ++e, out += 6)
      out[0] = xx[e], out[1] = yy[e], out[2] = zz ? zz[e] : 0.0, out[3] = xy[e], out[4] = 0.0,
      out[5] = 0.0;
  };
}

// A scalar array as it lies in memory.
Fill scalar_of(const double* v) {
  return [v](std::size_t first, std::size_t count, double* out) {
    std::copy(v + first, v + first + count, out);
  };
}

// The contact state of each node: 0 out of contact, 1 stick, 2 slip (surface nodes only; the two
// nodes of an edge in contact take its state), of every wheel's contact.
Fill contact_state_of(const StructuredMesh& mesh, const std::vector<const SoilContactInterface*>& contacts) {
  return [&mesh, contacts](std::size_t first, std::size_t count, double* out) {
    std::fill(out, out + count, 0.0);
    for (const SoilContactInterface* contact : contacts)
      for (const ContactNodeReport& c : contact->contact_nodes())
      for (int i = c.i; i <= c.i + (c.edge != 0.0 ? 1 : 0); ++i)  // both nodes of an edge point
        if (const std::size_t n = mesh.node(i, 0); n >= first && n < first + count)
          out[n - first] = c.state == ContactState::stick ? 1.0 : 2.0;
  };
}

}  // namespace

void FieldSnapshotWriter::make_sources(const SoilModel& soil, const std::vector<const SoilContactInterface*>& contacts) {
  const StructuredMesh& mesh = soil.mesh();
  const NodalState& s = soil.nodes();
  const std::size_t nn = soil.node_count(), ne = soil.element_count();
  points_ = {"points", 3, nn, VtuType::float64,
             [&soil](std::size_t first, std::size_t count, double* out) {
               for (std::size_t n = first; n < first + count; ++n, out += 3)
                 out[0] = soil.x(n), out[1] = soil.y(n), out[2] = 0.0;
             }};
  const auto f64 = VtuType::float64;
  point_sources_ = {{"displacement", 3, nn, f64, vtu_vector_of(s.ux.data(), s.uy.data())},
                    {"velocity", 3, nn, f64, vtu_vector_of(s.vx.data(), s.vy.data())},
                    {"acceleration", 3, nn, f64, vtu_vector_of(s.ax.data(), s.ay.data())},
                    {"initial_position", 3, nn, f64, vtu_vector_of(mesh.x.data(), mesh.y.data())},
                    {"contact_state", 1, nn, f64, contact_state_of(mesh, contacts)}};
  const double *sxx = soil.sxx().data(), *syy = soil.syy().data(), *szz = soil.szz().data();
  cell_sources_ = {
      {"stress", 6, ne, f64, tensor_of(sxx, syy, szz, soil.sxy().data())},
      {"strain", 6, ne, f64,
       tensor_of(soil.exx().data(), soil.eyy().data(), nullptr, soil.exy().data())},
      {"density", 1, ne, f64, scalar_of(soil.density().data())},
      {"pressure", 1, ne, f64, [sxx, syy, szz](std::size_t first, std::size_t count, double* out) {
         for (std::size_t e = first; e < first + count; ++e)
           *out++ = -(sxx[e] + syy[e] + szz[e]) / 3.0;
       }}};
  for (const ConstitutiveModel::ReportedField& r : soil.constitutive_model().reported_fields())
    cell_sources_.push_back({r.name, 1, ne, f64, [r](std::size_t first, std::size_t count, double* out) {
                               for (std::size_t e = first; e < first + count; ++e) *out++ = r.offset + r.values[e];
                             }});
  const PlasticState* plastic = soil.constitutive_model().plastic_state();
  if (!plastic) return;
  // model.md 3.3: the plastic strain tensor (xx, yy, zz, xy), the equivalent plastic strain and
  // the yield flag of the last update.
  cell_sources_.push_back({"plastic_strain", 6, ne, f64,
                           tensor_of(plastic->plastic_strain(0), plastic->plastic_strain(1),
                                     plastic->plastic_strain(3), plastic->plastic_strain(2))});
  cell_sources_.push_back(
      {"equivalent_plastic_strain", 1, ne, f64, scalar_of(plastic->equivalent_plastic_strain())});
  cell_sources_.push_back({"yielding", 1, ne, f64, scalar_of(plastic->yielding())});
}

void FieldSnapshotWriter::write(double time, const SoilModel& soil, const std::vector<const SoilContactInterface*>& contacts) {
  make_sources(soil, contacts);
  char name[64];
  std::snprintf(name, sizeof name, "fields/field_%04zu.vtu", entries_.size());
  const StructuredMesh& mesh = soil.mesh();
  if (encoding_ == VtuEncoding::raw) {
    AtomicFileWriter file(directory_ / name);
    stream_raw_vtu(mesh, points_, point_sources_, cell_sources_, room_,
                   [&file](std::string_view bytes) { file.write(bytes); });
    file.commit();
  } else {
    x_.resize(soil.node_count()), y_.resize(soil.node_count());
    for (std::size_t n = 0; n < soil.node_count(); ++n) x_[n] = soil.x(n), y_[n] = soil.y(n);
    point_arrays_.resize(point_sources_.size()), cell_arrays_.resize(cell_sources_.size());
    for (std::size_t k = 0; k < point_sources_.size(); ++k)
      fill_vtu_array(point_sources_[k], point_arrays_[k]);
    for (std::size_t k = 0; k < cell_sources_.size(); ++k)
      fill_vtu_array(cell_sources_[k], cell_arrays_[k]);
    if (cells_.empty()) cells_ = make_vtu_cells(mesh, encoding_);
    make_vtu(mesh, x_, y_, point_arrays_, cell_arrays_, encoding_, 0, cells_, text_);
    write_file_atomically(directory_ / name, text_.pieces());
  }
  entries_.emplace_back(time, name);
  write_file_atomically(directory_ / "fields.pvd", make_pvd(entries_));
}

}  // namespace wheelsoil
