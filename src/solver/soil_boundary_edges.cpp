// SoilModel: the forces of the boundary edges and of the side nodes (transmitting tractions, the firm base, the surface load; model.md 4).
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

void SoilModel::boundary_edge_terms(double t, std::size_t n_begin, std::size_t n_end) {
  const double c11 = model_->constrained_modulus(), g = model_->shear_modulus();
  const auto& vx = nodes_.vx;
  const auto& vy = nodes_.vy;
  // Transmitting edges (4.4): outward normal from the edge direction, oriented away from the
  // adjacent element's centroid.
  auto mine = [&](const BoundaryEdge& edge) { return edge.n1 >= n_begin && edge.n1 < n_end; };
  for (std::size_t k = 0; k < transmitting_edges_.size(); ++k) {
    const BoundaryEdge& edge = transmitting_edges_[k];
    if (!mine(edge)) continue;
    const double x1 = x(edge.n1), y1 = y(edge.n1), x2 = x(edge.n2), y2 = y(edge.n2);
    const double edge_length = std::hypot(x2 - x1, y2 - y1);
    double xc = 0.0, yc = 0.0;
    for (std::size_t n : mesh_.element_nodes(edge.element)) xc += 0.25 * x(n), yc += 0.25 * y(n);
    const auto [nx, ny] = outward_unit_normal(x1, y1, x2, y2, edge_length, xc, yc);
    const double rho = density_[edge.element];
    const double cd = std::sqrt(c11 / rho), cs = std::sqrt(g / rho);
    const EdgeForces ef =
        transmitting_edge_forces(boundaries_.transmitting, rho, cd, cs, x1, y1, x2, y2, nx, ny,
                                 vx[edge.n1], vy[edge.n1], vx[edge.n2], vy[edge.n2]);
    // Diagonal of the derivative of the linear part with respect to the node's own velocity,
    // rho l 3/8 (c_d n n^T + c_s t t^T) (from (3.108)); accelerations_from_forces treats it
    // implicitly.
    BoundaryEdgeTerms& terms = transmitting_terms_[k];
    terms = {ef.f1x,
             ef.f1y,
             ef.f2x,
             ef.f2y,
             0.375 * rho * edge_length * (cd * nx * nx + cs * ny * ny),
             0.375 * rho * edge_length * (cd * ny * ny + cs * nx * nx)};
    // The firm base's spring (4.5), from the displacement of the evaluation.
    if (has_firm_base() && base_springs_[k].length > 0.0) {
      const EdgeForces sf = firm_base_edge_forces(base_springs_[k], nodes_.ux[edge.n1], nodes_.uy[edge.n1],
                                                  nodes_.ux[edge.n2], nodes_.uy[edge.n2]);
      terms.s1x = sf.f1x, terms.s1y = sf.f1y, terms.s2x = sf.f2x, terms.s2y = sf.f2y;
    }
  }
  // Surface load (4.2, model.md 12): uniform pressure on the part of each half edge (the CV
  // boundary segment of its node) whose initial x lies inside [x_min, x_max]; it pushes along the
  // inward normal of the current surface.
  const SurfaceLoad& load = boundaries_.surface_load;
  const double pressure = load.pressure_at(t);
  if (pressure == 0.0) return;
  for (std::size_t k = 0; k < surface_edges_.size(); ++k) {
    const BoundaryEdge& edge = surface_edges_[k];
    if (!mine(edge)) continue;
    const double x1 = x(edge.n1), y1 = y(edge.n1), x2 = x(edge.n2), y2 = y(edge.n2);
    // Surface edges run in +x; the inward normal (into the soil, +y for a flat surface).
    const double inx = -(y2 - y1), iny = (x2 - x1);  // scaled by the edge length
    const double xa = mesh_.x[edge.n1], xb = mesh_.x[edge.n2], xm = 0.5 * (xa + xb);
    auto covered = [&](double lo, double hi) {
      const double overlap = std::max(0.0, std::min(hi, load.x_max) - std::max(lo, load.x_min));
      return hi > lo ? overlap / (xb - xa) : 0.0;  // fraction of the whole edge
    };
    const double w1 = covered(xa, xm), w2 = covered(xm, xb);
    surface_terms_[k] = {pressure * w1 * inx,
                         pressure * w1 * iny,
                         pressure * w2 * inx,
                         pressure * w2 * iny,
                         0.0,
                         0.0};
  }
}

void SoilModel::add_boundary_edge_terms(double t, std::size_t n_begin, std::size_t n_end) {
  for (auto n = std::lower_bound(boundary_nodes_.begin(), boundary_nodes_.end(), n_begin);
       n != boundary_nodes_.end() && *n < n_end; ++n)
    fbnd_x_[*n] = fbnd_y_[*n] = fload_x_[*n] = fload_y_[*n] = dash_x_[*n] = dash_y_[*n] = fbase_x_[*n] =
        fbase_y_[*n] = 0.0;
  auto mine = [&](std::size_t n) { return n >= n_begin && n < n_end; };
  for (std::size_t k = 0; k < transmitting_edges_.size(); ++k) {
    const BoundaryEdge& edge = transmitting_edges_[k];
    const BoundaryEdgeTerms& e = transmitting_terms_[k];
    if (mine(edge.n1))
      fbnd_x_[edge.n1] += e.f1x, fbnd_y_[edge.n1] += e.f1y, dash_x_[edge.n1] += e.kx,
          dash_y_[edge.n1] += e.ky, fbase_x_[edge.n1] += e.s1x, fbase_y_[edge.n1] += e.s1y;
    if (mine(edge.n2))
      fbnd_x_[edge.n2] += e.f2x, fbnd_y_[edge.n2] += e.f2y, dash_x_[edge.n2] += e.kx,
          dash_y_[edge.n2] += e.ky, fbase_x_[edge.n2] += e.s2x, fbase_y_[edge.n2] += e.s2y;
  }
  if (boundaries_.surface_load.pressure_at(t) == 0.0) return;
  for (std::size_t k = 0; k < surface_edges_.size(); ++k) {
    const BoundaryEdge& edge = surface_edges_[k];
    const BoundaryEdgeTerms& e = surface_terms_[k];
    if (mine(edge.n1)) fload_x_[edge.n1] += e.f1x, fload_y_[edge.n1] += e.f1y;
    if (mine(edge.n2)) fload_x_[edge.n2] += e.f2x, fload_y_[edge.n2] += e.f2y;
  }
}

// A node on a side of the grid: the scalar form of the gather, for any set of elements, with the
// boundary forces.
void SoilModel::side_node_force(int i, int j) {
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  const double c = settings_.damping;
  const bool hourglass = hourglass_forces_active();
  const std::size_t n = mesh_.node(i, j);
  // Gather in a fixed order: element (i,j) as local node 1, (i-1,j) as 2, (i-1,j-1) as 3,
  // (i,j-1) as 4 (f3 = -f1, f4 = -f2), with the hour-glass forces f_k = -Q gamma_k of the
  // Flanagan-Belytschko forms (model.md 2.7.2).
  double fx = 0.0, fy = 0.0, hx = 0.0, hy = 0.0;
  auto add_hourglass = [&](std::size_t e, std::size_t local) {
    if (!hourglass) return;
    const double gamma = hourglass_gamma(int(local), hg_c13_[e], hg_c24_[e]);
    hx -= hg_qx_[e] * gamma, hy -= hg_qy_[e] * gamma;
  };
  if (i < imax && j < jmax) {
    const std::size_t e = mesh_.element(i, j);
    fx += f1x_[e], fy += f1y_[e];
    add_hourglass(e, 0);
  }
  if (i > 0 && j < jmax) {
    const std::size_t e = mesh_.element(i - 1, j);
    fx += f2x_[e], fy += f2y_[e];
    add_hourglass(e, 1);
  }
  if (i > 0 && j > 0) {
    const std::size_t e = mesh_.element(i - 1, j - 1);
    fx -= f1x_[e], fy -= f1y_[e];
    add_hourglass(e, 2);
  }
  if (i < imax && j > 0) {
    const std::size_t e = mesh_.element(i, j - 1);
    fx -= f2x_[e], fy -= f2y_[e];
    add_hourglass(e, 3);
  }
  fint_x_[n] = fx, fint_y_[n] = fy;  // element forces alone, for the internal work
  if (hourglass) {
    fhg_x_[n] = hx, fhg_y_[n] = hy;  // apart, for the hour-glass work
    fx += hx, fy += hy;
  }
  const double m = nodes_.mass[n];
  const double vx = nodes_.vx[n], vy = nodes_.vy[n];
  fx += fres_x_[n] + fbnd_x_[n] + fload_x_[n] + fbase_x_[n] - c * m * vx;
  fy += fconst_y_[n] + fbnd_y_[n] + fload_y_[n] + fbase_y_[n] - c * m * vy;
  nodes_.fx[n] = fx;
  nodes_.fy[n] = fy;
}

}  // namespace wheelsoil
