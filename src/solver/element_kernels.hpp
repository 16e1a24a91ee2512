#pragma once
// The vectorised kernels of the element pass (model.md 2.2-2.7): one chunk of consecutive
// elements of one grid row at a time. In a row, the nodes of element k of the chunk are
// consecutive too (node 1 = top[k], 2 = top[k + 1], 3 = bottom[k + 1], 4 = bottom[k]), so every
// load is a plain vector load and the loops run over the elements of the chunk in SIMD lanes
// (AVX2 where the processor has it: platform/multiversion.hpp).
//
// A chunk is processed in three steps by SoilModel::element_pass:
//   1. element_kinematics_chunk: current geometry, area, density (2.24), the chunk's stable step
//      (2.6), strain increment and rotation (small strain or updated Lagrangian, with the
//      objective rotation of stress and strain), and the generalised hour-glass forces Q of the
//      Flanagan-Belytschko forms (2.7.2), which do not depend on the stress;
//   2. the constitutive model's update of the chunk (material/constitutive_model.hpp);
//   3. element_forces_chunk: element nodal forces of the new stress (3.80)-(3.87), written with
//      the hour-glass shape of step 1 to where the caller wants them (a row buffer).
// Every element's floating-point operations are those of the scalar formulas of
// element_geometry.hpp, flanagan_belytschko.hpp and incremental_rotation.hpp, in the same order.
#include <cstddef>

#include "material/constitutive_model.hpp"

namespace wheelsoil {

inline constexpr std::size_t kElementChunk = 128;

// `count` consecutive elements of one grid row, the first e0, whose local node 1 is node0; the
// nodes of the row below start nodes_per_row further on.
struct ElementChunk {
  std::size_t e0 = 0, node0 = 0, nodes_per_row = 0, count = 0;
};

// Hour-glass forces computed in the element pass (model.md 2.7.2, 2.7.3); Last and Harkness's
// velocity correction (2.7.1) has none.
enum class ElementHourglass { none, stiffness, viscous, assumed_strain };

// Whole-mesh arrays the kinematics read and write.
struct ElementPassArrays {
  // Nodal: initial coordinates, displacement, displacement of the previous evaluation (updated
  // Lagrangian), velocity (viscous hour-glass form).
  const double *x = nullptr, *y = nullptr, *ux = nullptr, *uy = nullptr;
  const double *ux_prev = nullptr, *uy_prev = nullptr, *vx = nullptr, *vy = nullptr;
  // Element constants: initial area; initial mean gradient (small strain); the small-strain
  // hour-glass stiffness k_hg,0 (initial_hourglass_shapes; its shape is in hg_c13, hg_c24).
  const double *area0 = nullptr, *gx13 = nullptr, *gx24 = nullptr, *gy13 = nullptr, *gy24 = nullptr;
  const double* hg_stiffness0 = nullptr;
  // The constant hour-glass shape of the small-strain stiffness form (the coefficients c13, c24 of
  // flanagan_belytschko.hpp; nullptr otherwise).
  const double *hg_c13 = nullptr, *hg_c24 = nullptr;
  // Element state: current area and density; hour-glass forces Q.
  double *area = nullptr, *density = nullptr;
  double *hg_qx = nullptr, *hg_qy = nullptr;
  double rho0 = 0.0;  // initial density
  double c11 = 0.0;   // constrained modulus of the hour-glass form
  double stable_c11 = 0.0;  // constrained modulus of the stable step (ConstitutiveModel::stable_step_modulus)
  double bending_modulus = 0.0;     // E' = E / (1 - nu^2) of the assumed-strain form (2.7.3)
  double hourglass_strength = 0.0;  // s of the Flanagan-Belytschko forms, the scale of 2.7.3
  // Whether this pass measures the elements' shape quality beside their corner Jacobians
  // (model.md 2.9): every SoilModel::kQualityEvery-th evaluation.
  bool measure_quality = true;
};

// Per-chunk results of step 1 for steps 2 and 3, indexed by the element's place in the chunk.
struct ElementChunkScratch {
  double dexx[kElementChunk], deyy[kElementChunk], dexy[kElementChunk];  // strain increments
  double spin[kElementChunk];  // rotation increments (updated Lagrangian)
  // The squared shortest inter-nodal distance times the density, l^2 rho (the squared stable
  // step times C11, model.md 2.6), kg/m.
  double length2_density[kElementChunk];
  // Diagonals of the current geometry for the nodal forces: y4 - y2, x4 - x2, y1 - y3, x1 - x3.
  double dy42[kElementChunk], dx42[kElementChunk], dy13[kElementChunk], dx13[kElementChunk];
  // Hour-glass shape of the current geometry (updated-Lagrangian stiffness and viscous forms).
  double c13[kElementChunk], c24[kElementChunk];
  // Shape quality of the current geometry (solver/element_quality.hpp, model.md 2.9): the
  // smallest corner Jacobian of every pass, the rest when the pass measures it.
  double min_jacobian[kElementChunk], min_sine[kElementChunk], max_cosine[kElementChunk];
  double min_cosine[kElementChunk], aspect_ratio[kElementChunk];
  double hourglass_energy[kElementChunk];  // per element, with the shape quality
};

// Where step 3 puts the chunk's results, each pointer at the chunk's first element: the nodal
// forces of local nodes 1 and 2 (those of 3 and 4 are their negatives) and, for the forms whose
// shape changes with the geometry, its coefficients (nullptr otherwise).
struct ElementRowOutputs {
  double *f1x = nullptr, *f1y = nullptr, *f2x = nullptr, *f2y = nullptr;
  double *c13 = nullptr, *c24 = nullptr;
};

// What step 1 finds of the chunk as a whole: its smallest squared stable step (model.md 2.6),
// s^2; how many of its elements have a corner Jacobian that is not positive (inverted or
// degenerate corners, model.md 2.9); and the extremes of their shape quality
// (solver/element_quality.hpp): the smallest scaled Jacobian, the largest and the smallest corner
// cosine, the largest aspect ratio.
struct ChunkStability {
  double min_dt2 = 0.0;
  std::size_t not_positive = 0;
  double min_sine = 1e300, max_cosine = -1e300, min_cosine = 1e300, max_aspect = 0.0;
  double hourglass_stored = 0.0;  // J/m held by the stiffness form's hour-glass springs (2.7.2)
};

// Step 1 for the chunk; `f` holds the whole-mesh strain and stress (rotated and incremented in
// place). The smallest step is min(l^2 rho) / C11: a correctly rounded division by a positive
// number is monotone, so this is the smallest of the elements' l^2 rho / C11, bit for bit, with
// one division per chunk instead of one per element. Neither the minimum nor the count depends
// on the order in which the vector lanes take the elements.
ChunkStability element_kinematics_chunk(bool updated_lagrangian, ElementHourglass hourglass,
                                        const ElementPassArrays& a, const ElementFields& f,
                                        const ElementChunk& c, ElementChunkScratch& s);

// Step 3: the nodal forces of the new stress, and the shape of step 1 where it changes.
void element_forces_chunk(const ElementFields& f, const ElementChunk& c,
                          const ElementChunkScratch& s, const ElementRowOutputs& out);

// The hour-glass amplitudes h of Last and Harkness's velocity correction (model.md 2.7.1) of the
// chunk's elements: h = sum G v - (sum G x) dv/dx - (sum G y) dv/dy, G = (+1, -1, +1, -1), with
// the mean gradient of the current geometry; (vx, vy) the velocities being corrected.
void last_harkness_amplitudes_chunk(const double* x, const double* y, const double* ux,
                                    const double* uy, const double* vx, const double* vy,
                                    const ElementChunk& c, double* hgx, double* hgy);

}  // namespace wheelsoil
