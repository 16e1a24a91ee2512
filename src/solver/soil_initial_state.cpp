// SoilModel: the initial state (geostatic stress, element constants, prescribed sides, boundary edges, the firm base, the residual force; model.md 2.2, 3.5, 4).
#include "solver/soil_model.hpp"

#include <malloc.h>
#include <omp.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include "boundary/transmitting_boundary.hpp"
#include "material/incremental_rotation.hpp"
#include "material/plastic_state.hpp"
#include "solver/dof_updates.hpp"
#include "solver/element_geometry.hpp"
#include "solver/element_quality.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "solver/node_kernels.hpp"
#include "solver/soil_sides.hpp"

namespace wheelsoil {

namespace {

// The initial surface (j = 0, the first imax + 1 reference positions) above the point x, linear
// between surface nodes and constant beyond the ends: the geostatic stress uses the depth below it.
double initial_surface_y(const StructuredMesh& mesh, double xq) {
  const double* x = mesh.x.data();
  const double* y = mesh.y.data();
  const std::size_t k = std::size_t(
      std::clamp<std::ptrdiff_t>(std::upper_bound(x, x + mesh.imax + 1, xq) - x, 1, mesh.imax));
  const double s = std::clamp((xq - x[k - 1]) / (x[k] - x[k - 1]), 0.0, 1.0);
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

}  // namespace

void SoilModel::compute_initial_state() {
  initialize_elements();
  // An elasto-plastic soil takes an initial stress beyond its yield surface back to it (model.md
  // 2.4, 3.3); the residual force then holds the admissible stress at rest.
  ElementFields f = fields_view();
  if (model_->admit_initial_stress(f, element_count()) > 0) {
    std::copy(sxx_.begin(), sxx_.end(), sxx0_.begin());
    std::copy(syy_.begin(), syy_.end(), syy0_.begin());
    std::copy(sxy_.begin(), sxy_.end(), sxy0_.begin());
    std::copy(szz_.begin(), szz_.end(), szz0_.begin());
  }
  if (hourglass_forces_active() && settings_.hourglass == HourglassControl::flanagan_belytschko &&
      settings_.kinematics == Kinematics::small_strain)
    initial_hourglass_shapes();
  prescribe_fixed_and_roller_sides();
  collect_boundary_edges();
  for (std::size_t n = 0; n < node_count(); ++n) inv_mass_[n] = 1.0 / nodes_.mass[n];
  make_firm_base();
  const_force_y_from_gravity_and_residual();  // without the residual force, for its evaluation
  if (settings_.residual_force) compute_residual_force();
  const_force_y_from_gravity_and_residual();
}

void SoilModel::const_force_y_from_gravity_and_residual() {
  const double g = settings_.gravity;
  for (std::size_t n = 0; n < node_count(); ++n) fconst_y_[n] = nodes_.mass[n] * g + fres_y_[n];
}

double SoilModel::lateral_earth_pressure() const {
  const double nu = model_->poisson_ratio();
  return settings_.k0 ? *settings_.k0 : nu / (1.0 - nu);
}

void SoilModel::initialize_elements() {
  const double k0 = lateral_earth_pressure();
  for (std::size_t e = 0; e < element_count(); ++e) initialize_element(e, k0);
}

void SoilModel::initialize_element(std::size_t e, double k0) {
  const double rho0 = settings_.density;
  // Element geometry, CV mass parts (3.10)-(3.13), mean-gradient coefficients (3.62)-(3.70).
  const auto nd = mesh_.element_nodes(e);
  ElementGeometry g;
  for (int k = 0; k < 4; ++k) g.x[k] = mesh_.x[nd[k]], g.y[k] = mesh_.y[nd[k]];
  const double a = g.area();
  if (!(min_corner_jacobian(g) > 0.0)) {  // a reflex or degenerate corner (model.md 2.9)
    throw InvertedElementError(e, int(e % std::size_t(mesh_.imax)), int(e / std::size_t(mesh_.imax)), a, g);
  }
  area0_[e] = area_[e] = a;
  density_[e] = rho0;
  const double* x = g.x;
  const double* y = g.y;
  const double x0 = 0.25 * (x[0] + x[1] + x[2] + x[3]), y0 = 0.25 * (y[0] + y[1] + y[2] + y[3]);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) % 4, km = (k + 3) % 4;
    mk_[std::size_t(k)][e] = rho0 * ((x[k] - x0) * (y[kp] - y[km]) - (y[k] - y0) * (x[kp] - x[km])) / 4.0;
    nodes_.mass[nd[k]] += mk_[std::size_t(k)][e];
  }
  const MeanGradient g0 = g.mean_gradient_dividing(a);
  gx13_[e] = g0.x13, gx24_[e] = g0.x24, gy13_[e] = g0.y13, gy24_[e] = g0.y24;
  // Geostatic initial stress at the centroid depth (model.md 2.4): the depth below the initial
  // surface above the centroid (y_c for a flat surface at y = 0).
  if (settings_.initial_stress == InitialStress::geostatic) {
    syy0_[e] = -rho0 * settings_.gravity * (y0 - initial_surface_y(mesh_, x0));
    sxx0_[e] = szz0_[e] = k0 * syy0_[e];
  }
  sxx_[e] = sxx0_[e], syy_[e] = syy0_[e], sxy_[e] = sxy0_[e], szz_[e] = szz0_[e];
}

void SoilModel::prescribe_fixed_and_roller_sides() {
  // Prescribed components of fixed and roller sides (corners combine both sides). A roller side
  // is axis-aligned (checked by the constructor): its normal velocity is the y component on the
  // surface and the bottom, the x component on the rear and the front.
  for (BoundarySide side : kAllSides) {
    const BoundaryType type = boundaries_[side];
    if (type != BoundaryType::fixed && type != BoundaryType::roller) continue;
    const bool horizontal = runs_along_x(side);
    for (int s = 0; s <= side_edge_count(mesh_, side); ++s) {
      const std::size_t n = side_node(mesh_, side, s);
      if (type == BoundaryType::fixed || !horizontal) nodes_.fixed_x[n] = 1;
      if (type == BoundaryType::fixed || horizontal) nodes_.fixed_y[n] = 1;
    }
  }
}

void SoilModel::collect_boundary_edges() {
  // Boundary edges: transmitting sides and the surface (for the surface load).
  auto add_edges = [&](BoundarySide side, std::vector<BoundaryEdge>& out) {
    if (side == BoundarySide::surface || side == BoundarySide::bottom) {
      const int j = side == BoundarySide::surface ? 0 : mesh_.jmax;
      const int je = side == BoundarySide::surface ? 0 : mesh_.jmax - 1;
      for (int i = 0; i < mesh_.imax; ++i)
        out.push_back({mesh_.node(i, j), mesh_.node(i + 1, j), mesh_.element(i, je), side});
    } else {
      const int i = side == BoundarySide::rear ? 0 : mesh_.imax;
      const int ie = side == BoundarySide::rear ? 0 : mesh_.imax - 1;
      for (int j = 0; j < mesh_.jmax; ++j)
        out.push_back({mesh_.node(i, j), mesh_.node(i, j + 1), mesh_.element(ie, j), side});
    }
  };
  for (BoundarySide s : kAllSides)
    if (boundaries_[s] == BoundaryType::transmitting) add_edges(s, transmitting_edges_);
  if (boundaries_[BoundarySide::surface] == BoundaryType::free && boundaries_.surface_load.enabled)
    add_edges(BoundarySide::surface, surface_edges_);
  for (const auto* edges : {&transmitting_edges_, &surface_edges_})
    for (const auto& edge : *edges)
      boundary_nodes_.push_back(edge.n1), boundary_nodes_.push_back(edge.n2);
  std::sort(boundary_nodes_.begin(), boundary_nodes_.end());
  boundary_nodes_.erase(std::unique(boundary_nodes_.begin(), boundary_nodes_.end()),
                        boundary_nodes_.end());
  for (std::size_t n : boundary_nodes_) on_boundary_[n] = 1;
  transmitting_terms_.assign(transmitting_edges_.size(), BoundaryEdgeTerms{});
  surface_terms_.assign(surface_edges_.size(), BoundaryEdgeTerms{});
}

void SoilModel::make_firm_base() {
  // model.md 4.5: a spring on each transmitting bottom edge, from the initial geometry and the
  // soil's long-term moduli; the normal points away from the adjacent element's centroid.
  if (!boundaries_.firm_base_depth) return;
  if (boundaries_[BoundarySide::bottom] != BoundaryType::transmitting)
    throw std::invalid_argument("boundaries.firm_base_depth needs a transmitting bottom (the springs act "
                                "in parallel with its dashpots); the bottom is " +
                                std::string(to_string(boundaries_[BoundarySide::bottom])));
  const double depth = *boundaries_.firm_base_depth;
  const double m_long = model_->long_term_constrained_modulus(), g_long = model_->long_term_shear_modulus();
  base_springs_.assign(transmitting_edges_.size(), FirmBaseSpring{});
  std::vector<double> node_stiffness(node_count(), 0.0);
  for (std::size_t k = 0; k < transmitting_edges_.size(); ++k) {
    const BoundaryEdge& edge = transmitting_edges_[k];
    if (edge.side != BoundarySide::bottom) continue;
    const double x1 = mesh_.x[edge.n1], y1 = mesh_.y[edge.n1], x2 = mesh_.x[edge.n2], y2 = mesh_.y[edge.n2];
    if (!(depth > std::max(y1, y2)))
      throw std::invalid_argument("boundaries.firm_base_depth = " + std::to_string(depth) +
                                  " m is not below the domain's bottom (" + std::to_string(std::max(y1, y2)) +
                                  " m deep at x = " + std::to_string(0.5 * (x1 + x2)) +
                                  " m): give a deeper stratum, or \"none\" for the pure dashpot");
    double xc = 0.0, yc = 0.0;
    for (std::size_t n : mesh_.element_nodes(edge.element)) xc += 0.25 * mesh_.x[n], yc += 0.25 * mesh_.y[n];
    const auto [nx, ny] = outward_unit_normal(x1, y1, x2, y2, std::hypot(x2 - x1, y2 - y1), xc, yc);
    base_springs_[k] = firm_base_spring(x1, y1, x2, y2, nx, ny, depth, m_long, g_long);
    const double bound = firm_base_node_stiffness_bound(base_springs_[k]);
    node_stiffness[edge.n1] += bound, node_stiffness[edge.n2] += bound;
  }
  // A node on a spring K alone is stable for dt < 2 sqrt(m/K); with its elements, whose limit is
  // dt_e, 1/dt^2 = 1/dt_e^2 + K/(4m) bounds the node's highest frequency (model.md 2.6).
  for (std::size_t n = 0; n < node_count(); ++n)
    base_inverse_dt2_ = std::max(base_inverse_dt2_, node_stiffness[n] / (4.0 * nodes_.mass[n]));
}

void SoilModel::compute_residual_force() {
  // Residual force (3.18): the discrete right-hand side of the initial state at rest, without
  // damping (the element pass gathers the forces of most nodes already).
  std::fill(fres_x_.begin(), fres_x_.end(), 0.0);
  std::fill(fres_y_.begin(), fres_y_.end(), 0.0);
  const double damping = settings_.damping;
  settings_.damping = 0.0;
  interior_accelerated_ = false;  // the forces of every node are needed
  element_pass(0.0, nullptr);
  for (auto* v : {&fbnd_x_, &fbnd_y_, &fload_x_, &fload_y_, &fbase_x_, &fbase_y_})
    std::fill(v->begin(), v->end(), 0.0);
  node_pass(std::nullopt);
  settings_.damping = damping;
  for (std::size_t n = 0; n < node_count(); ++n) {
    fres_x_[n] = -nodes_.fx[n];
    fres_y_[n] = -nodes_.fy[n];
  }
  energies_ = SoilEnergies{};
}

}  // namespace wheelsoil
