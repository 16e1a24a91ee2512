#pragma once
// The mesh motion of an ALE soil (model.md 2.10): where the nodes go at a remap.
//
// - Surface nodes (j = 0) slide along the material surface toward the place that divides the arc
//   length between their two neighbours in the initial grid's proportion (a smoothing of their
//   spacing along the surface, steep or not), each along the chord of its two neighbours, one
//   after the other from the rear: a move along that chord leaves
//   the shoelace area under the surface polygon unchanged, so the relocation keeps the enclosed
//   area (and with it the mass and the rut) to round-off. A node in contact moves so too: a move
//   along the chord of two nodes on the rim ends at most the sagitta h^2 / (8 R) inside the rim,
//   which the contact's projection (model.md 5.2) takes back as a displacement of the material,
//   at no cost in mass; putting it onto the rim in the mesh motion would change the enclosed
//   area. The ends of an edge that the body holds at an edge point stay.
// - Interior nodes go toward the target of the smoother (AleSmoother), from the positions after
//   the surface's relocation; one Jacobi sweep per remap, so that the mesh relaxes over remaps.
// - The nodes of the sides and the bottom and the two end nodes of the surface stay (they move
//   with the material: Lagrangian).
// Every node moves at most `max_move` of the shortest edge of its elements per remap, so that the
// swept regions stay small against the elements (solver/swept_remap.hpp).
#include <cstdint>
#include <vector>

#include "mesh/structured_mesh.hpp"
#include "parameters/choice_words.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

enum class MeshMotion { lagrangian, ale };
// The words of solver.mesh_motion ("lagrangian", "ale").
inline const ChoiceWords<MeshMotion>& mesh_motion_words() {
  static const ChoiceWords<MeshMotion> words{{"lagrangian", MeshMotion::lagrangian}, {"ale", MeshMotion::ale}};
  return words;
}

// The interior's smoother: a Laplacian in the initial grid's parametric coordinates (each node
// toward the average of its four neighbours weighted by the inverse initial distances, of which
// the initial grid is the fixed point), or the straight columns between surface and bottom at the
// initial grid's mean depth fractions.
enum class AleSmoother { laplacian, columns };

struct AleSettings {
  int every = 10;                 // steps between remaps; 0: none by count
  // A remap at once when a node has moved this fraction of the shortest edge of its elements
  // since the last remap (checked every step); 0: never.
  double trigger_move = 0.1;
  // A remap at once when the smallest corner angle falls below this (measured every
  // SoilModel::kQualityEvery-th evaluation), deg; 0: never.
  double trigger_angle_deg = 20;
  double max_move = 0.25;  // the largest move per remap, of the shortest edge of a node's elements
  AleSmoother smoother = AleSmoother::laplacian;
};

// How each surface node i (0..imax) may move at a remap: along the surface, or not at all.
enum class SurfaceNodeRule : std::uint8_t { free, held };

class AleMeshMotion {
 public:
  // `initial`: the initial grid (its rows' mean depth fractions are the interior's target).
  AleMeshMotion(const StructuredMesh& initial, AleSettings settings);
  const AleSettings& settings() const { return settings_; }
  // The relocated node coordinates: (x, y) hold the current ones on entry (StructuredMesh
  // numbering) and the new ones on return; `surface`: one rule per surface node (imax + 1).
  void relocate(const std::vector<SurfaceNodeRule>& surface, std::vector<double>& x,
                std::vector<double>& y);
  // Whether a node of (x, y) has moved more than trigger_move of its shortest edge since the
  // positions of the last remap (the initial ones before the first); mark_remapped keeps (x, y)
  // as those.
  bool moved_beyond_trigger(const double* x, const double* y) const;
  void mark_remapped(const std::vector<double>& x, const std::vector<double>& y);
  // A window that follows the wheel shifted its soil by one column (SoilModel::shift_window,
  // model.md 2.11); `reference`: the soil's reference mesh after the shift. No allocation.
  void shift_window(const StructuredMesh& reference);
  void visit(Archive& a) {  // checkpoints: the positions of the last remap
    a.array("ale.last_x", last_x_);
    a.array("ale.last_y", last_y_);
    a.array("ale.weights", weights_);  // a window that follows the wheel shifts them
    a.array("ale.surface_x0", x0_);
    if (a.loading()) mark_remapped(std::vector<double>(last_x_), std::vector<double>(last_y_));
  }

 private:
  void relocate_surface(const std::vector<SurfaceNodeRule>& surface, std::vector<double>& x,
                        std::vector<double>& y) const;
  int imax_, jmax_;
  std::vector<double> x0_;        // initial x of the surface nodes
  std::vector<double> fraction_;  // per row j: the mean depth fraction of the initial grid
  std::vector<double> cap_;       // per node: the largest move of this remap, m
  struct Weights {
    double left = 0.0, right = 0.0, up = 0.0, down = 0.0;
  };
  std::vector<Weights> weights_;    // per interior node: the Laplacian's
  static Weights laplacian_weights(const StructuredMesh& initial, int i, int j);
  std::vector<double> tx_, ty_;     // the interior's targets
  // An interior node whose target is closer than this fraction of its shortest edge stays: the
  // remap then leaves its elements' state bit for bit.
  static constexpr double kSmallestMove = 1e-3;
  void shortest_edges(const std::vector<double>& x, const std::vector<double>& y);
  std::vector<double> shortest_;  // per node: the shortest edge of its elements, m
  std::vector<double> last_x_, last_y_, trigger2_;  // positions of the last remap; (trigger_move l)^2
  AleSettings settings_;
};

}  // namespace wheelsoil
