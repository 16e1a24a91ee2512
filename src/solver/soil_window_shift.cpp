// SoilModel: the shift of a window that follows the wheel by one column (model.md 2.11).
#include <algorithm>
#include <stdexcept>

#include "material/plastic_state.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "solver/soil_model.hpp"

namespace wheelsoil {

namespace {

// Shifts a row-major array of rows of `row` values left by one within each row: value i + 1 of
// every row moves to i. (One move of the whole array does it: the last value of each row takes
// the first of the next, which the caller overwrites with the entering column.)
template <class T>
void shift_rows(std::vector<T>& a) {
  if (a.size() > 1) std::copy(a.begin() + 1, a.end(), a.begin());
}
template <class T>
void shift_rows(T* a, std::size_t size) {
  if (size > 1) std::copy(a + 1, a + size, a);
}

// The rows of the model's history: each of its arrays holds one value per element.
std::size_t history_arrays(const ConstitutiveModel& model, std::size_t elements) {
  return model.history_size() / elements;
}

}  // namespace

void SoilModel::prepare_window_shifts() {
  const std::size_t ne = element_count(), jmax = std::size_t(mesh_.jmax);
  if (model_->history_size() % ne != 0)
    throw std::logic_error("the model's history is not a set of per-element arrays: a window cannot shift it");
  const std::size_t arrays = 4 + history_arrays(*model_, ne);
  entering_state_.assign(arrays * jmax, 0.0);
  const double* history = model_->history_data();
  const std::vector<double>* stresses[] = {&sxx0_, &syy0_, &sxy0_, &szz0_};
  for (std::size_t j = 0; j < jmax; ++j) {
    const std::size_t e = mesh_.element(mesh_.imax - 1, int(j));
    for (std::size_t a = 0; a < 4; ++a) entering_state_[a * jmax + j] = (*stresses[a])[e];
    for (std::size_t a = 4; a < arrays; ++a) entering_state_[a * jmax + j] = history[(a - 4) * ne + e];
  }
  entering_y_.assign(jmax + 1, 0.0);
  for (std::size_t j = 0; j <= jmax; ++j) entering_y_[j] = mesh_.y[mesh_.node(mesh_.imax, int(j))];
}

double SoilModel::keep_cut_as_constant_force(const double* vx, const double* vy) {
  // Node column 1 loses element column 0: what those elements exerted on it at the last
  // evaluation (the stress's nodal forces, (3.80)-(3.87), and the hour-glass forces) becomes part
  // of its constant force, and their corner masses leave with their weight (the constant force
  // keeps m g of them), so that the node's force is what it was. Returns the kinetic energy that
  // leaves: node column 0 and the corner masses of column 1.
  const double g = settings_.gravity;
  const bool hourglass = hourglass_forces_active();
  double kinetic = 0.0;
  for (int j = 0; j <= mesh_.jmax; ++j) {
    const std::size_t n = mesh_.node(0, j);
    kinetic += 0.5 * nodes_.mass[n] * (vx[n] * vx[n] + vy[n] * vy[n]);
  }
  for (int j = 0; j < mesh_.jmax; ++j) {
    const std::size_t e = mesh_.element(0, j);
    // Node (1, j) is the element's local node 2, node (1, j + 1) its local node 3 (f3 = -f1).
    const std::size_t n2 = mesh_.node(1, j), n3 = mesh_.node(1, j + 1);
    double f2x = f2x_[e], f2y = f2y_[e], f3x = -f1x_[e], f3y = -f1y_[e];
    if (hourglass) {
      const double gamma2 = hourglass_gamma(1, hg_c13_[e], hg_c24_[e]);
      const double gamma3 = hourglass_gamma(2, hg_c13_[e], hg_c24_[e]);
      f2x -= hg_qx_[e] * gamma2, f2y -= hg_qy_[e] * gamma2;
      f3x -= hg_qx_[e] * gamma3, f3y -= hg_qy_[e] * gamma3;
    }
    const double m2 = mk_[1][e], m3 = mk_[2][e];
    fres_x_[n2] += f2x, fres_y_[n2] += f2y + m2 * g, nodes_.mass[n2] -= m2;
    fres_x_[n3] += f3x, fres_y_[n3] += f3y + m3 * g, nodes_.mass[n3] -= m3;
    kinetic += 0.5 * m2 * (vx[n2] * vx[n2] + vy[n2] * vy[n2]) + 0.5 * m3 * (vx[n3] * vx[n3] + vy[n3] * vy[n3]);
  }
  if (const PlasticState* plastic = model_->plastic_state())
    for (int j = 0; j < mesh_.jmax; ++j) departed_dissipation_ += plastic->dissipation()[mesh_.element(0, j)];
  return kinetic;
}

void SoilModel::shift_arrays_one_column() {
  // Every array of the soil's state moves with its column. Those that belong to the window's
  // sides stay: the prescribed components, the boundary edges' forces and dashpots (made again
  // at every evaluation for the nodes of the edges), the firm base's springs.
  for (auto* v : {&nodes_.ux, &nodes_.uy, &nodes_.vx, &nodes_.vy, &nodes_.ax, &nodes_.ay, &nodes_.fx, &nodes_.fy,
                  &nodes_.mass, &fres_x_, &fres_y_, &fconst_y_, &ux_prev_, &uy_prev_, &fint_x_, &fint_y_, &fhg_x_,
                  &fhg_y_, &inv_mass_, &mesh_.x, &mesh_.y})
    shift_rows(*v);
  shift_rows(coupled_);
  for (auto* v : {&area0_, &area_, &density_, &gx13_, &gx24_, &gy13_, &gy24_, &exx_, &eyy_, &exy_, &sxx_, &syy_,
                  &sxy_, &szz_, &sxx0_, &syy0_, &sxy0_, &szz0_, &f1x_, &f1y_, &f2x_, &f2y_, &hgx_, &hgy_, &hg_qx_,
                  &hg_qy_, &hg_c13_, &hg_c24_, &hg_stiffness_, &mk_[0], &mk_[1], &mk_[2], &mk_[3]})
    shift_rows(*v);
  shift_rows(model_->history_data(), model_->history_size());
}

double SoilModel::enter_column(const double* column_x, const double* column_y, const double* vx, const double* vy) {
  // The entering nodes: at rest, at their reference positions, their masses and forces made
  // from the entering elements alone.
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  for (int j = 0; j <= jmax; ++j) {
    const std::size_t n = mesh_.node(imax, j);
    mesh_.x[n] = column_x[j], mesh_.y[n] = column_y[j];
    for (auto* v : {&nodes_.ux, &nodes_.uy, &nodes_.vx, &nodes_.vy, &nodes_.ax, &nodes_.ay, &nodes_.fx, &nodes_.fy,
                    &nodes_.mass, &fres_x_, &fres_y_, &ux_prev_, &uy_prev_, &fint_x_, &fint_y_, &fhg_x_, &fhg_y_})
      (*v)[n] = 0.0;
    coupled_[n] = 0;
  }
  // The entering elements: the undisturbed soil of the start. A column of the front column's
  // reference geometry takes its initial stresses and history; another (an uneven strip) its own
  // geostatic stress, returned to the yield surface as at the start (model.md 2.4).
  const double k0 = lateral_earth_pressure();
  const bool template_geometry = std::equal(entering_y_.begin(), entering_y_.end(), column_y);
  const std::size_t ne = element_count(), rows = std::size_t(jmax), arrays = entering_state_.size() / rows;
  double* history = model_->history_data();
  std::vector<double>* stresses[] = {&sxx0_, &syy0_, &sxy0_, &szz0_};
  ElementFields f = fields_view();
  double kinetic_in = 0.0;
  for (int j = 0; j < jmax; ++j) {
    const std::size_t e = mesh_.element(imax - 1, j);
    // The old front nodes (imax - 1, j), (imax - 1, j + 1) gain the new corner masses with their
    // velocity: the kinetic energy the column brings in.
    const std::size_t n1 = mesh_.node(imax - 1, j), n4 = mesh_.node(imax - 1, j + 1);
    const double m1_before = nodes_.mass[n1], m4_before = nodes_.mass[n4];
    initialize_element(e, k0);
    kinetic_in += 0.5 * (nodes_.mass[n1] - m1_before) * (vx[n1] * vx[n1] + vy[n1] * vy[n1]) +
                  0.5 * (nodes_.mass[n4] - m4_before) * (vx[n4] * vx[n4] + vy[n4] * vy[n4]);
    for (std::size_t a = 4; a < arrays; ++a) history[(a - 4) * ne + e] = entering_state_[a * rows + std::size_t(j)];
    if (template_geometry) {
      for (std::size_t a = 0; a < 4; ++a) (*stresses[a])[e] = entering_state_[a * rows + std::size_t(j)];
    } else {  // initialize_element set sigma = sigma_0
      model_->return_to_yield_surface(f, e, e + 1);
      sxx0_[e] = sxx_[e], syy0_[e] = syy_[e], sxy0_[e] = sxy_[e], szz0_[e] = szz_[e];
    }
    sxx_[e] = sxx0_[e], syy_[e] = syy0_[e], sxy_[e] = sxy0_[e], szz_[e] = szz0_[e];
    exx_[e] = eyy_[e] = exy_[e] = 0.0;
    f1x_[e] = f1y_[e] = f2x_[e] = f2y_[e] = hgx_[e] = hgy_[e] = hg_qx_[e] = hg_qy_[e] = 0.0;
    if (!hg_c13_.empty()) hg_c13_[e] = hg_c24_[e] = 0.0;
    if (!hg_stiffness_.empty()) initial_hourglass_shape(e);
    // The residual force (3.18) of the entering element: -(F_int(sigma_0) + m g) at its nodes, on
    // the reference geometry, as at the start.
    if (settings_.residual_force) {
      const auto nd = mesh_.element_nodes(e);
      ElementGeometry reference;
      for (std::size_t k = 0; k < 4; ++k) reference.x[k] = mesh_.x[nd[k]], reference.y[k] = mesh_.y[nd[k]];
      const ElementNodalForces fe = reference.nodal_forces(sxx0_[e], syy0_[e], sxy0_[e]);
      const double fx[4] = {fe.f1x, fe.f2x, -fe.f1x, -fe.f2x}, fy[4] = {fe.f1y, fe.f2y, -fe.f1y, -fe.f2y};
      for (std::size_t k = 0; k < 4; ++k)
        fres_x_[nd[k]] -= fx[k], fres_y_[nd[k]] -= fy[k] + mk_[k][e] * settings_.gravity;
    }
  }
  return kinetic_in;
}

SoilModel::DepartedSurfaceNode SoilModel::shift_window(const double* column_x, const double* column_y,
                                                       double* carried_vx, double* carried_vy) {
  if (entering_y_.empty()) throw std::logic_error("SoilModel::shift_window before prepare_window_shifts");
  const std::size_t n0 = mesh_.node(0, 0);
  const DepartedSurfaceNode departed{mesh_.x[n0], mesh_.y[n0], nodes_.ux[n0], nodes_.uy[n0]};
  const double* vx = carried_vx ? carried_vx : nodes_.vx.data();
  const double* vy = carried_vy ? carried_vy : nodes_.vy.data();
  const double kinetic_out = keep_cut_as_constant_force(vx, vy);
  shift_arrays_one_column();
  for (double* v : {carried_vx, carried_vy}) {
    if (!v) continue;
    shift_rows(v, node_count());
    for (int j = 0; j <= mesh_.jmax; ++j) v[mesh_.node(mesh_.imax, j)] = 0.0;
  }
  const double kinetic_in = enter_column(column_x, column_y, vx, vy);
  // The constant forces and inverse masses of the columns whose masses or residual forces changed.
  const double g = settings_.gravity;
  for (int i : {0, mesh_.imax - 1, mesh_.imax})
    for (int j = 0; j <= mesh_.jmax; ++j) {
      const std::size_t n = mesh_.node(i, j);
      inv_mass_[n] = 1.0 / nodes_.mass[n];
      fconst_y_[n] = nodes_.mass[n] * g + fres_y_[n];
    }
  energies_.window += kinetic_out - kinetic_in;
  kinetic_after_update_ += kinetic_in - kinetic_out;
  return departed;
}

}  // namespace wheelsoil
