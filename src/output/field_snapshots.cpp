#include "output/field_snapshots.hpp"

#include <cstdio>

#include "material/plastic_state.hpp"
#include "output/output_files.hpp"
#include "output/vtu_writer.hpp"

namespace wheelsoil {

FieldSnapshotWriter::FieldSnapshotWriter(std::filesystem::path run_directory)
    : directory_(std::move(run_directory)) {
  std::filesystem::create_directories(directory_ / "fields");
}

void FieldSnapshotWriter::write(double time, const SoilModel& soil,
                                const SoilContactInterface* contact) {
  const StructuredMesh& mesh = soil.mesh();
  const NodalState& s = soil.nodes();
  const std::size_t nn = soil.node_count(), ne = soil.element_count();
  std::vector<double> x(nn), y(nn);
  VtuArray disp{"displacement", 3, {}}, vel{"velocity", 3, {}}, acc{"acceleration", 3, {}};
  VtuArray initial{"initial_position", 3, {}},
      state{"contact_state", 1, std::vector<double>(nn, 0.0)};
  for (VtuArray* a : {&disp, &vel, &acc, &initial}) a->values.reserve(3 * nn);
  for (std::size_t n = 0; n < nn; ++n) {
    x[n] = soil.x(n), y[n] = soil.y(n);
    disp.values.insert(disp.values.end(), {s.ux[n], s.uy[n], 0.0});
    vel.values.insert(vel.values.end(), {s.vx[n], s.vy[n], 0.0});
    acc.values.insert(acc.values.end(), {s.ax[n], s.ay[n], 0.0});
    initial.values.insert(initial.values.end(), {mesh.x[n], mesh.y[n], 0.0});
  }
  if (contact)
    for (const ContactNodeReport& c : contact->contact_nodes())
      state.values[mesh.node(c.i, 0)] = c.state == ContactState::stick ? 1.0 : 2.0;
  VtuArray stress{"stress", 6, {}}, strain{"strain", 6, {}}, density{"density", 1, soil.density()};
  VtuArray pressure{"pressure", 1, {}};
  stress.values.reserve(6 * ne), strain.values.reserve(6 * ne), pressure.values.reserve(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    stress.values.insert(stress.values.end(),
                         {soil.sxx()[e], soil.syy()[e], soil.szz()[e], soil.sxy()[e], 0.0, 0.0});
    strain.values.insert(strain.values.end(),
                         {soil.exx()[e], soil.eyy()[e], 0.0, soil.exy()[e], 0.0, 0.0});
    pressure.values.push_back(-(soil.sxx()[e] + soil.syy()[e] + soil.szz()[e]) / 3.0);
  }
  std::vector<VtuArray> cells;
  for (VtuArray* a : {&stress, &strain, &density, &pressure}) cells.push_back(std::move(*a));
  if (const PlasticState* plastic = soil.constitutive_model().plastic_state()) {
    // model.md 3.3: the plastic strain tensor (xx, yy, zz, xy), the equivalent plastic strain and
    // the yield flag of the last update.
    VtuArray plastic_strain{"plastic_strain", 6, {}};
    plastic_strain.values.reserve(6 * ne);
    for (std::size_t e = 0; e < ne; ++e)
      plastic_strain.values.insert(
          plastic_strain.values.end(),
          {plastic->plastic_strain(0)[e], plastic->plastic_strain(1)[e],
           plastic->plastic_strain(3)[e], plastic->plastic_strain(2)[e], 0.0, 0.0});
    const double* eq = plastic->equivalent_plastic_strain();
    const double* yielding = plastic->yielding();
    cells.push_back(std::move(plastic_strain));
    cells.push_back({"equivalent_plastic_strain", 1, std::vector<double>(eq, eq + ne)});
    cells.push_back({"yielding", 1, std::vector<double>(yielding, yielding + ne)});
  }
  char name[64];
  std::snprintf(name, sizeof name, "fields/field_%04zu.vtu", entries_.size());
  std::vector<VtuArray> points;
  for (VtuArray* a : {&disp, &vel, &acc, &initial, &state}) points.push_back(std::move(*a));
  if (cells_.empty()) cells_ = make_vtu_cells(mesh, VtuEncoding::binary);
  write_file_atomically(directory_ / name,
                        make_vtu(mesh, x, y, points, cells, VtuEncoding::binary, 0, cells_));
  entries_.emplace_back(time, name);
  write_file_atomically(directory_ / "fields.pvd", make_pvd(entries_));
}

}  // namespace wheelsoil
