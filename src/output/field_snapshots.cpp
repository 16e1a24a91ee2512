#include "output/field_snapshots.hpp"

#include <algorithm>
#include <cstdio>

#include "material/plastic_state.hpp"
#include "output/output_files.hpp"
#include "output/vtu_writer.hpp"

namespace wheelsoil {

FieldSnapshotWriter::FieldSnapshotWriter(std::filesystem::path run_directory, VtuEncoding encoding)
    : directory_(std::move(run_directory)), encoding_(encoding) {
  std::filesystem::create_directories(directory_ / "fields");
}

namespace {

// The array `name` of `components` x `count` values, its values left to be filled: `arrays[k]`,
// made at the first snapshot and reused (its values keep their capacity).
std::vector<double>& reuse(std::vector<VtuArray>& arrays, std::size_t k, const char* name,
                           int components, std::size_t count) {
  if (arrays.size() <= k) arrays.resize(k + 1);
  VtuArray& a = arrays[k];
  a.name = name, a.components = components, a.type = VtuType::float64;
  a.values.resize(std::size_t(components) * count);
  return a.values;
}

}  // namespace

void FieldSnapshotWriter::fill_point_arrays(const SoilModel& soil,
                                            const SoilContactInterface* contact) {
  const StructuredMesh& mesh = soil.mesh();
  const NodalState& s = soil.nodes();
  const std::size_t nn = soil.node_count();
  x_.resize(nn), y_.resize(nn);
  double* disp = reuse(points_, 0, "displacement", 3, nn).data();
  double* vel = reuse(points_, 1, "velocity", 3, nn).data();
  double* acc = reuse(points_, 2, "acceleration", 3, nn).data();
  double* initial = reuse(points_, 3, "initial_position", 3, nn).data();
  std::vector<double>& state = reuse(points_, 4, "contact_state", 1, nn);
  for (std::size_t n = 0; n < nn; ++n) {
    x_[n] = soil.x(n), y_[n] = soil.y(n);
    disp[3 * n] = s.ux[n], disp[3 * n + 1] = s.uy[n], disp[3 * n + 2] = 0.0;
    vel[3 * n] = s.vx[n], vel[3 * n + 1] = s.vy[n], vel[3 * n + 2] = 0.0;
    acc[3 * n] = s.ax[n], acc[3 * n + 1] = s.ay[n], acc[3 * n + 2] = 0.0;
    initial[3 * n] = mesh.x[n], initial[3 * n + 1] = mesh.y[n], initial[3 * n + 2] = 0.0;
  }
  std::fill(state.begin(), state.end(), 0.0);
  if (contact)
    for (const ContactNodeReport& c : contact->contact_nodes())
      state[mesh.node(c.i, 0)] = c.state == ContactState::stick ? 1.0 : 2.0;
}

void FieldSnapshotWriter::fill_cell_arrays(const SoilModel& soil) {
  const std::size_t ne = soil.element_count();
  double* stress = reuse(cells_data_, 0, "stress", 6, ne).data();
  double* strain = reuse(cells_data_, 1, "strain", 6, ne).data();
  std::vector<double>& density = reuse(cells_data_, 2, "density", 1, ne);
  double* pressure = reuse(cells_data_, 3, "pressure", 1, ne).data();
  const double *sxx = soil.sxx().data(), *syy = soil.syy().data(), *szz = soil.szz().data(),
               *sxy = soil.sxy().data();
  for (std::size_t e = 0; e < ne; ++e) {
    double* t = stress + 6 * e;
    t[0] = sxx[e], t[1] = syy[e], t[2] = szz[e], t[3] = sxy[e], t[4] = 0.0, t[5] = 0.0;
    double* g = strain + 6 * e;
    g[0] = soil.exx()[e], g[1] = soil.eyy()[e], g[2] = 0.0, g[3] = soil.exy()[e], g[4] = 0.0,
    g[5] = 0.0;
    pressure[e] = -(sxx[e] + syy[e] + szz[e]) / 3.0;
  }
  std::copy(soil.density().begin(), soil.density().end(), density.begin());
  const PlasticState* plastic = soil.constitutive_model().plastic_state();
  if (!plastic) {
    cells_data_.resize(4);
    return;
  }
  // model.md 3.3: the plastic strain tensor (xx, yy, zz, xy), the equivalent plastic strain and
  // the yield flag of the last update.
  double* ep = reuse(cells_data_, 4, "plastic_strain", 6, ne).data();
  for (std::size_t e = 0; e < ne; ++e) {
    double* t = ep + 6 * e;
    t[0] = plastic->plastic_strain(0)[e], t[1] = plastic->plastic_strain(1)[e],
    t[2] = plastic->plastic_strain(3)[e], t[3] = plastic->plastic_strain(2)[e], t[4] = 0.0,
    t[5] = 0.0;
  }
  const double* eq = plastic->equivalent_plastic_strain();
  const double* yielding = plastic->yielding();
  std::vector<double>& eq_values = reuse(cells_data_, 5, "equivalent_plastic_strain", 1, ne);
  std::copy(eq, eq + ne, eq_values.begin());
  std::vector<double>& yield_values = reuse(cells_data_, 6, "yielding", 1, ne);
  std::copy(yielding, yielding + ne, yield_values.begin());
}

void FieldSnapshotWriter::write(double time, const SoilModel& soil,
                                const SoilContactInterface* contact) {
  fill_point_arrays(soil, contact);
  fill_cell_arrays(soil);
  char name[64];
  std::snprintf(name, sizeof name, "fields/field_%04zu.vtu", entries_.size());
  const StructuredMesh& mesh = soil.mesh();
  if (cells_.empty()) cells_ = make_vtu_cells(mesh, encoding_);
  make_vtu(mesh, x_, y_, points_, cells_data_, encoding_, 0, cells_, text_);
  write_file_atomically(directory_ / name, text_.pieces());
  entries_.emplace_back(time, name);
  write_file_atomically(directory_ / "fields.pvd", make_pvd(entries_));
}

}  // namespace wheelsoil
