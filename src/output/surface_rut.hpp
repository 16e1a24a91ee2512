#pragma once
// The surface a run leaves (surface.csv) and the rut the wheel left in it (results.rut_depth),
// model.md 10.
//
// surface.csv, at the end of a run: for every surface node (j = 0) its initial x, its x now, and
// its displacement ux, uy (y down: uy > 0 is settlement). For an elasto-plastic soil also
// uy_plastic, the settlement that the plastic strain alone gives: the column integral
//   uy_plastic(i) = - sum_j eps_p,yy h_j
// down the elements under the node (the mean of its two columns; h_j the initial height of the
// element). It is the permanent settlement once the elastic strain has recovered, exact when the
// plastic strain is compatible and no residual stress is locked in; an estimate otherwise.
//
// rut_depth: the mean uy of the surface nodes the wheel has left, those whose initial x lies in
// [x_touchdown + L, x_rear - L], with x_touchdown the wheel centre's x at the first contact,
// x_rear the rear end of the contact patch at the end (the centre's x when out of contact) and L
// the contact length at the end: one contact length at each end is left out, where the wheel
// came down and where it still presses.
#include <filesystem>
#include <optional>
#include <vector>

#include "solver/soil_model.hpp"

namespace wheelsoil {

struct SurfaceNodeState {
  double x0, x, ux, uy;
  double uy_plastic;  // NaN for a soil that does not yield
};

std::vector<SurfaceNodeState> surface_state(const SoilModel& soil);

struct RutMeasure {
  double depth;      // mean settlement, m
  double x_from, x_to;  // the stretch measured (initial x), m
  int nodes;         // surface nodes in it
};

// The rut over [x_touchdown + L, x_rear - L]; nothing when no surface node lies there.
std::optional<RutMeasure> measure_rut(const std::vector<SurfaceNodeState>& surface,
                                      double x_touchdown, double x_rear, double contact_length);

// Writes surface.csv (atomically).
void write_surface_csv(const std::filesystem::path& file,
                       const std::vector<SurfaceNodeState>& surface);

}  // namespace wheelsoil
