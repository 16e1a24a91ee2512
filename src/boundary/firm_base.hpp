#pragma once
// The firm base under a transmitting bottom (model.md 4.5): the static stiffness of the soil
// layer between the domain's bottom and a firm stratum at depth H, in parallel with the bottom's
// dashpots (4.4). A local Winkler term: each bottom edge, at depth D(x) below y = 0, carries the
// traction
//   sigma_n = -k_n u_n ,  sigma_t = -k_t u_t ,   k_n = M / (H - D),  k_t = G / (H - D)
// with u the displacement of the edge, M the constrained and G the shear modulus of the layer
// (the soil's long-term moduli). Lysmer and Kuhlemeyer's (1969) dashpots with a spring in
// parallel, as the spring-dashpot boundaries of Deeks and Randolph (1994) and Kellezi (2000), with
// the spring the static stiffness of the layer down to the stratum.
#include "boundary/transmitting_boundary.hpp"

namespace wheelsoil {

// The default depth of the firm stratum below y = 0 of a scenario that names none, m
// (docs/scenario.md, model.md 4.5).
inline constexpr double kDefaultFirmBaseDepth = 3.0;

// The spring of one bottom edge, from its initial geometry: its length, the outward unit normal
// (away from the soil) and the stiffnesses per unit length, Pa/m.
struct FirmBaseSpring {
  double length = 0.0;
  double nx = 0.0, ny = 0.0;
  double k_normal = 0.0, k_tangential = 0.0;
};

// The spring of the edge from (x1, y1) to (x2, y2) (initial coordinates, y down) with outward
// unit normal (nx, ny) over a stratum at depth `base_depth` (> both y), for a layer of
// constrained modulus M and shear modulus G: the layer's thickness is taken at the edge's
// midpoint.
FirmBaseSpring firm_base_spring(double x1, double y1, double x2, double y2, double nx, double ny,
                                double base_depth, double constrained_modulus,
                                double shear_modulus);

// Nodal forces of the spring for the edge's nodal displacements u1, u2 (linear along the edge):
// each half edge goes to its nearer node, int_0^{l/2} u ds = l/8 (3 u1 + u2) as for the dashpots
// (3.108).
EdgeForces firm_base_edge_forces(const FirmBaseSpring& s, double u1x, double u1y, double u2x,
                                 double u2y);

// The largest stiffness the edge gives one of its nodes, N/m per unit width: its row sum,
// l/2 max(k_n, k_t), a bound of the edge's largest eigenvalue (for the stable time step).
double firm_base_node_stiffness_bound(const FirmBaseSpring& s);

}  // namespace wheelsoil
