// The remap of an ALE soil onto its moved mesh (model.md 2.10): SoilModel::remap_to and what it
// rebuilds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solver/assumed_strain_hourglass.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "solver/soil_model.hpp"

namespace wheelsoil {

double SoilModel::hourglass_spring_energy(std::size_t begin, std::size_t end) const {
  if (!hourglass_springs()) return 0.0;
  const bool assumed = settings_.hourglass == HourglassControl::assumed_strain;
  const double c11 = model_->constrained_modulus(), s = settings_.hourglass_strength;
  double sum = 0.0;
  for (std::size_t e = begin; e < end; ++e) {
    const ElementGeometry g = current_geometry(e);
    if (assumed) {
      sum += bending_energy(bending_stiffness(g, s * bending_modulus()), hg_qx_[e], hg_qy_[e]);
    } else {
      const double k = settings_.kinematics == Kinematics::updated_lagrangian
                           ? s * c11 * hourglass_beta(g.mean_gradient(), g.area())
                           : hg_stiffness_[e];
      sum += 0.5 * (hg_qx_[e] * hg_qx_[e] + hg_qy_[e] * hg_qy_[e]) / k;
    }
  }
  return sum;
}

namespace {

// Calls f(begin, end) for each run of consecutive indices of the ascending list.
template <class F>
void for_each_run(const std::vector<std::size_t>& list, F&& f) {
  for (std::size_t k = 0; k < list.size();) {
    std::size_t l = k + 1;
    while (l < list.size() && list[l] == list[l - 1] + 1) ++l;
    f(list[k], list[l - 1] + 1);
    k = l;
  }
}

}  // namespace

SoilModel::StoredEnergies SoilModel::remap_stored_energies() const {
  // The stored elastic energy and the hour-glass springs' of the active elements: the others do
  // not change.
  const InitialStressFields s0{sxx0_.data(), syy0_.data(), sxy0_.data(), szz0_.data()};
  ElementFields f{const_cast<double*>(exx_.data()), const_cast<double*>(eyy_.data()),
                  const_cast<double*>(exy_.data()), const_cast<double*>(sxx_.data()),
                  const_cast<double*>(syy_.data()), const_cast<double*>(sxy_.data()),
                  const_cast<double*>(szz_.data())};
  StoredEnergies sum;
  for_each_run(remap_.active_elements(), [&](std::size_t b, std::size_t e) {
    sum.elastic += model_->stored_energy(f, s0, area_.data(), b, e);
    sum.springs += hourglass_spring_energy(b, e);
  });
  return sum;
}

void SoilModel::static_imbalance(double* fx, double* fy) const {
  // F_int(sigma_0) + m g of the active elements on the current mesh, at their nodes: the part of
  // what the residual force (3.18) balances that the move changes.
  const double g = settings_.gravity;
  for (std::size_t n : remap_nodes_) fx[n] = 0.0, fy[n] = 0.0;
  for (std::size_t e : remap_.active_elements()) {
    const auto nd = mesh_.element_nodes(e);
    const ElementNodalForces f = current_geometry(e).nodal_forces(sxx0_[e], syy0_[e], sxy0_[e]);
    fx[nd[0]] += f.f1x, fy[nd[0]] += f.f1y, fx[nd[1]] += f.f2x, fy[nd[1]] += f.f2y;
    fx[nd[2]] -= f.f1x, fy[nd[2]] -= f.f1y, fx[nd[3]] -= f.f2x, fy[nd[3]] -= f.f2y;
    for (int k = 0; k < 4; ++k) fy[nd[std::size_t(k)]] += mk_[std::size_t(k)][e] * g;
  }
}

void SoilModel::rebuild_corner_masses() {
  // The CV mass parts (3.10)-(3.13) of the moved elements with their remapped densities; the nodal
  // masses of their nodes summed again in element order, as at the start.
  for (std::size_t e : remap_.active_elements()) {
    const ElementGeometry g = current_geometry(e);
    const double* x = g.x;
    const double* y = g.y;
    const double x0 = 0.25 * (x[0] + x[1] + x[2] + x[3]), y0 = 0.25 * (y[0] + y[1] + y[2] + y[3]);
    for (int k = 0; k < 4; ++k) {
      const int kp = (k + 1) % 4, km = (k + 3) % 4;
      mk_[std::size_t(k)][e] =
          density_[e] * ((x[k] - x0) * (y[kp] - y[km]) - (y[k] - y0) * (x[kp] - x[km])) / 4.0;
    }
  }
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  const std::size_t row = std::size_t(imax + 1);
  for (std::size_t n : remap_nodes_) {
    const int i = int(n % row), j = int(n / row);
    double m = 0.0;
    // Elements (i-1, j-1), (i, j-1), (i-1, j), (i, j): ascending, with the node as their local
    // node 3, 4, 2, 1.
    const int ei[4] = {i - 1, i, i - 1, i}, ej[4] = {j - 1, j - 1, j, j}, k[4] = {2, 3, 1, 0};
    for (int c = 0; c < 4; ++c)
      if (ei[c] >= 0 && ei[c] < imax && ej[c] >= 0 && ej[c] < jmax)
        m += mk_[std::size_t(k[c])][mesh_.element(ei[c], ej[c])];
    nodes_.mass[n] = m;
    inv_mass_[n] = 1.0 / m;
  }
}

void SoilModel::element_means(const double* vx, const double* vy) {
  // The mass-weighted mean of the nodal field, with the corner masses before the move, of every
  // element the remap reads (the active ones and their neighbours, whose values enter the
  // gradients), then remapped.
  for (std::size_t e : remap_.read_elements()) {
    const auto nd = mesh_.element_nodes(e);
    double px = 0.0, py = 0.0, m = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double mk = mk_[std::size_t(k)][e];
      px += mk * vx[nd[std::size_t(k)]], py += mk * vy[nd[std::size_t(k)]], m += mk;
    }
    remap_mean_x_[e] = px / m, remap_mean_y_[e] = py / m;
  }
  remap_.remap_per_mass(remap_mean_x_.data());
  remap_.remap_per_mass(remap_mean_y_.data());
}

void SoilModel::distribute_mean_change(const double* mean_x, const double* mean_y, double* vx, double* vy) {
  // The remapped element momentum m' v' less what the old nodal field carries with the new corner
  // masses, sum_k m'_k v_k, goes to the element's nodes in proportion to their corner masses: the
  // total momentum is the remapped one (conservative), and a uniform field stays uniform.
  for (std::size_t n : remap_nodes_) remap_dx_[n] = 0.0, remap_dy_[n] = 0.0;
  for (std::size_t e : remap_.active_elements()) {
    const auto nd = mesh_.element_nodes(e);
    const double m = remap_.new_mass()[e];
    double px = m * mean_x[e], py = m * mean_y[e];
    for (int k = 0; k < 4; ++k) {
      const double mk = mk_[std::size_t(k)][e];
      px -= mk * vx[nd[std::size_t(k)]], py -= mk * vy[nd[std::size_t(k)]];
    }
    for (int k = 0; k < 4; ++k) {
      const double share = mk_[std::size_t(k)][e] / m;
      remap_dx_[nd[std::size_t(k)]] += share * px, remap_dy_[nd[std::size_t(k)]] += share * py;
    }
  }
  for (std::size_t n : remap_nodes_) {
    vx[n] = nodes_.fixed_x[n] ? 0.0 : vx[n] + remap_dx_[n] * inv_mass_[n];
    vy[n] = nodes_.fixed_y[n] ? 0.0 : vy[n] + remap_dy_[n] * inv_mass_[n];
  }
}

double SoilModel::kinetic_energy_of(const double* vx, const double* vy) const {
  double sum = 0.0;
  for (std::size_t n = 0; n < node_count(); ++n) sum += nodes_.mass[n] * (vx[n] * vx[n] + vy[n] * vy[n]);
  return 0.5 * sum;
}

double SoilModel::remap_kinetic_energy(const double* vx, const double* vy) const {
  double sum = 0.0;
  for (std::size_t n : remap_nodes_) sum += nodes_.mass[n] * (vx[n] * vx[n] + vy[n] * vy[n]);
  return 0.5 * sum;
}

void SoilModel::collect_remap_nodes() {
  // The nodes of the active elements, ascending.
  const std::size_t nn = node_count();
  if (remap_node_stamp_.size() != nn) remap_node_stamp_.assign(nn, 0), remap_nodes_.reserve(nn);
  ++remap_stamp_;
  remap_nodes_.clear();
  for (std::size_t e : remap_.active_elements())
    for (std::size_t n : mesh_.element_nodes(e))
      if (remap_node_stamp_[n] != remap_stamp_) remap_node_stamp_[n] = remap_stamp_, remap_nodes_.push_back(n);
  std::sort(remap_nodes_.begin(), remap_nodes_.end());
}

SoilModel::RemapOutcome SoilModel::remap_to(const double* x_new, const double* y_new, double* vx,
                                            double* vy) {
  if (settings_.kinematics != Kinematics::updated_lagrangian)
    throw std::logic_error("the remap of an ALE soil needs updated-Lagrangian kinematics");
  const std::size_t nn = node_count(), ne = element_count();
  for (auto* v : {&remap_x_old_, &remap_y_old_, &remap_dx_, &remap_dy_, &remap_ex_, &remap_ey_,
                  &remap_fx_, &remap_fy_})
    v->resize(nn);
  for (auto* v : {&remap_mean_x_, &remap_mean_y_, &remap_vx_, &remap_vy_, &remap_wx_, &remap_wy_,
                  &remap_axm_, &remap_aym_})
    v->resize(ne);
  for (std::size_t n = 0; n < nn; ++n) remap_x_old_[n] = x(n), remap_y_old_[n] = y(n);
  remap_.prepare(mesh_.imax, mesh_.jmax, remap_x_old_.data(), remap_y_old_.data(), x_new, y_new);
  collect_remap_nodes();
  RemapOutcome out;
  out.courant = remap_.courant();
  if (remap_.active_elements().empty()) return out;

  // What the state holds before: stored elastic and hour-glass spring energy, kinetic energy.
  const StoredEnergies stored_before = remap_stored_energies();
  const double kinetic_before = remap_kinetic_energy(vx, vy);
  if (settings_.residual_force) static_imbalance(remap_ex_.data(), remap_ey_.data());

  remap_.remap_density(density_.data());
  for (std::vector<double>* f : {&exx_, &eyy_, &exy_, &sxx_, &syy_, &sxy_, &szz_, &sxx0_, &syy0_,
                                 &sxy0_, &szz0_, &hg_qx_, &hg_qy_})
    remap_.remap_per_volume(f->data());
  for (const StateVariable& v : state_variables_) remap_.remap(v.remap, v.values);

  // The nodal fields: the integrator's velocities, the evaluation velocities and accelerations,
  // each from its element means with the old corner masses, then onto the new ones.
  double* fields[3][2] = {{vx, vy}, {nodes_.vx.data(), nodes_.vy.data()}, {nodes_.ax.data(), nodes_.ay.data()}};
  std::vector<double>* means[3][2] = {{&remap_vx_, &remap_vy_}, {&remap_wx_, &remap_wy_}, {&remap_axm_, &remap_aym_}};
  for (int k = 0; k < 3; ++k) {
    element_means(fields[k][0], fields[k][1]);
    for (std::size_t e : remap_.active_elements())
      (*means[k][0])[e] = remap_mean_x_[e], (*means[k][1])[e] = remap_mean_y_[e];
  }
  // The moved mesh: displacements (the strain increment of the next evaluation starts here),
  // areas, densities, corner and nodal masses.
  for (std::size_t n : remap_nodes_) {
    nodes_.ux[n] = x_new[n] - mesh_.x[n], nodes_.uy[n] = y_new[n] - mesh_.y[n];
    ux_prev_[n] = nodes_.ux[n], uy_prev_[n] = nodes_.uy[n];
  }
  for (std::size_t e : remap_.active_elements()) {
    area_[e] = remap_.new_area()[e];
    area0_[e] = remap_.new_mass()[e] / settings_.density;  // rho = rho_0 A_0 / A (2.24)
  }
  rebuild_corner_masses();
  for (int k = 0; k < 3; ++k)
    distribute_mean_change(means[k][0]->data(), means[k][1]->data(), fields[k][0], fields[k][1]);
  // The residual force keeps balancing the discretisation error of the initial stress: it changes
  // by what the move changes of F_int(sigma_0) + m g.
  if (settings_.residual_force) {
    static_imbalance(remap_fx_.data(), remap_fy_.data());
    for (std::size_t n : remap_nodes_) {
      fres_x_[n] -= remap_fx_[n] - remap_ex_[n];
      fres_y_[n] -= remap_fy_[n] - remap_ey_[n];
    }
  }
  for (std::size_t n : remap_nodes_) fconst_y_[n] = nodes_.mass[n] * settings_.gravity + fres_y_[n];

  ElementFields f = fields_view();
  for_each_run(remap_.active_elements(), [&](std::size_t b, std::size_t e) {
    out.returned_to_yield += model_->return_to_yield_surface(f, b, e);
  });
  const StoredEnergies stored_after = remap_stored_energies();
  const double kinetic_after = remap_kinetic_energy(vx, vy);
  // Booked so that the balance stays closed: what the stored energies lose moves from the
  // columns that held it (the stress work, the hour-glass forces' work, the kinetic energy) to
  // energy_remap. (The plastic dissipation's total changes only through the surface's slivers;
  // the balance reads it as part of the stress work, whose total stays.)
  const double elastic = stored_before.elastic - stored_after.elastic;
  const double springs = stored_before.springs - stored_after.springs;
  out.energy_removed = elastic + springs + (kinetic_before - kinetic_after);
  energies_.internal_work -= elastic;
  energies_.hourglass -= springs;
  energies_.remap += out.energy_removed;
  kinetic_after_update_ += kinetic_after - kinetic_before;
  ++remaps_;
  return out;
}

}  // namespace wheelsoil
