#pragma once
// The vectorised kernels of the node passes (model.md 2.3, 2.7.2, 12) for the interior nodes of a
// grid row: a node (i, j) with 0 < i < imax and 0 < j < jmax has all four elements, lies on no
// transmitting or loaded edge (their forces and dashpots are zero there), and its elements are
// consecutive along the row, so the loops over a run of such nodes are plain vector loops (AVX2
// where the processor has it: platform/multiversion.hpp). The nodes on the sides of the grid go
// through the scalar code of SoilModel, which handles every case; both compute the same
// floating-point operations in the same order for each node. The energy terms of the interior
// nodes are summed in four lanes (LaneSum).
#include <cstddef>
#include <cstdint>

namespace wheelsoil {

// A run of `count` interior nodes of one row: the first is node n0, and the element of which it
// is local node 1 is e0 (elements along a row: e0 - 1 is its element as local node 2, e0 - imax
// - 1 as 3, e0 - imax as 4).
struct InteriorNodeRun {
  std::size_t n0 = 0, e0 = 0, imax = 0, count = 0;
};

// What the nodes of grid rows j and j + 1 gather from the elements of row j, each pointer at the
// row's first element (i = 0): the element nodal forces of local nodes 1 and 2, the hour-glass
// forces Q and shape coefficients (flanagan_belytschko.hpp; nullptr without Flanagan-Belytschko
// forces).
struct ElementRowForces {
  const double *f1x = nullptr, *f1y = nullptr, *f2x = nullptr, *f2y = nullptr;
  const double *qx = nullptr, *qy = nullptr, *c13 = nullptr, *c24 = nullptr;
};

struct NodeForceArrays {
  // The elements of the nodes' row j (the node is their local node 1 or 2) and of row j - 1 (3
  // or 4).
  ElementRowForces above, below;
  // Nodal: mass and velocity (for the damping only), the constant forces: the residual force
  // fres_x and the vertical m g + fres_y.
  const double *mass = nullptr, *vx = nullptr, *vy = nullptr;
  const double *fres_x = nullptr, *fconst_y = nullptr;
  // Out: gathered element forces (internal work), hour-glass forces, total force.
  double *fint_x = nullptr, *fint_y = nullptr, *fhg_x = nullptr, *fhg_y = nullptr;
  double *fx = nullptr, *fy = nullptr;
  double damping = 0.0;  // mass-proportional damping c, 1/s
};

// Total force of the interior nodes i = 1 .. imax - 1 of a row, the first of which is node n0:
// gather (fixed order: the node as local node 1, 2, 3, 4), hour-glass forces, gravity, damping,
// residual force.
void interior_node_forces(const NodeForceArrays& a, std::size_t n0, std::size_t imax);

inline constexpr std::size_t kNodeRun = 256;  // longest run of interior_accelerations

struct AccelerationArrays {
  const double *fx = nullptr, *fy = nullptr, *mass = nullptr, *inv_mass = nullptr;
  const std::uint8_t *fixed_x = nullptr, *fixed_y = nullptr;
  const double *v_before_x = nullptr, *v_before_y = nullptr;  // before the coming update
  const double *fint_x = nullptr, *fint_y = nullptr, *fhg_x = nullptr, *fhg_y = nullptr;
  const double *fres_x = nullptr, *fconst_y = nullptr;  // constant forces (NodeForceArrays)
  double *ax = nullptr, *ay = nullptr;
  // The central difference's kick, v_before + kick_dt a, written here (the arrays of v_before),
  // or nullptr.
  double *kicked_x = nullptr, *kicked_y = nullptr;
};

// A sum over the interior nodes of a row in four lanes: node k of a run (the runs start at
// multiples of 4 from the row's first interior node) is added to lane k mod 4, each lane in node
// order, and the lanes are combined as (l0 + l1) + (l2 + l3). The order is fixed by the grid,
// not by the vector width or the threads: both clones of the kernels and any number of threads
// give the same bits. (The lanes are what a vector register sums at once.)
struct LaneSum {
  double lane[4] = {0.0, 0.0, 0.0, 0.0};
  double combined() const { return (lane[0] + lane[1]) + (lane[2] + lane[3]); }
};

// The energy terms of SoilModel::accelerations_from_forces over the interior nodes of a row.
struct NodeEnergySums {
  LaneSum internal, hourglass, constant, kinetic;
};

// a = F/m (zero on prescribed components) of the run's nodes (count <= kNodeRun), for a soil
// without mass-proportional damping (no implicit dashpot term off the boundary), and the work
// terms over the coming update v_new = v_before + kick a, added to `sums`.
void interior_accelerations(const AccelerationArrays& a, std::size_t n0, std::size_t count,
                            double kick_dt, bool hourglass_forces, NodeEnergySums& sums);

// The central difference's evaluation of an undamped soil computes the accelerations of the
// interior nodes in the element pass, with their gather (interior_node_accelerations): their
// forces are then neither stored nor read again (no coupling acts on an interior node: the
// contact acts on the surface row). The work of a force F over the coming update,
// F . (v_before + (kick/2) a) kick, needs the kick, which is known only once every element's
// stable step is: so each row's terms are kept as the lane sums of F . v_before and F . a, and
// the work is (S_v + (kick/2) S_a) kick (accelerations_from_forces). interior_kick then makes
// the kick and the kinetic energy after it.
struct NodeAccelerationArrays {
  const double* inv_mass = nullptr;
  const std::uint8_t *fixed_x = nullptr, *fixed_y = nullptr;
  const double *v_before_x = nullptr, *v_before_y = nullptr;  // before the coming update
  double *ax = nullptr, *ay = nullptr;
};

// One row's work coefficients: for the element forces (internal work), the hour-glass forces
// and the constant forces, the sums of F . v_before (_v) and of F . a (_a) over its interior
// nodes.
struct NodeWorkCoefficients {
  LaneSum internal_v, internal_a, hourglass_v, hourglass_a, constant_v, constant_a;
};

// For the interior nodes i = 1 .. imax - 1 of a row (the first is node n0), of a soil without
// mass-proportional damping: the total force of interior_node_forces (the same operations) and
// the acceleration of interior_accelerations, a = F/m (zero on prescribed components), written
// to a.ax, a.ay; the work coefficients added to `w`. Nothing is written to the force arrays of
// `f` (fint, fhg, fx, fy).
void interior_node_accelerations(const NodeForceArrays& f, const NodeAccelerationArrays& a,
                                 std::size_t n0, std::size_t imax, NodeWorkCoefficients& w);

struct KickArrays {
  const double *mass = nullptr, *ax = nullptr, *ay = nullptr;
  const double *v_before_x = nullptr, *v_before_y = nullptr;
  double *kicked_x = nullptr, *kicked_y = nullptr;  // the arrays of v_before, or nullptr
};

// For a run of nodes (count <= kNodeRun) whose accelerations are known: the kinetic energy after
// the coming update v_new = v_before + kick a, 0.5 m |v_new|^2, added to `kinetic`, and with
// kicked_x, kicked_y, v_new written there.
void interior_kick(const KickArrays& a, std::size_t n0, std::size_t count, double kick_dt,
                   LaneSum& kinetic);

// Last and Harkness's nodal velocity correction (model.md 2.7.1) of a run of interior nodes
// (count <= kNodeRun): the mass-weighted average of the elements' corrections -(h/4) G_k,
// applied to (vx, vy) in place, and the kinetic energy it removes, added to `removed`.
struct LastHarknessArrays {
  const double* mk[4] = {nullptr, nullptr, nullptr, nullptr};  // CV mass parts m_k,e
  const double *hgx = nullptr, *hgy = nullptr;                 // element amplitudes h
  const double* mass = nullptr;
  const std::uint8_t *fixed_x = nullptr, *fixed_y = nullptr;
  double *vx = nullptr, *vy = nullptr;
  double kappa = 1.0;
};
void interior_last_harkness_correction(const LastHarknessArrays& a, const InteriorNodeRun& run,
                                       LaneSum& removed);

// Whether each of the `count` nodes has a finite sum u_x + u_y + v_x + v_y + a_x + a_y: the sum
// of the sums times zero is zero if so, and NaN if not (inf * 0 and NaN * 0 are NaN), in any
// order of addition, so the loop is a vector reduction with no early exit (the scan that every
// step of a run makes, run/run_guards.hpp).
bool nodes_finite(const double* ux, const double* uy, const double* vx, const double* vy,
                  const double* ax, const double* ay, std::size_t count);

}  // namespace wheelsoil
