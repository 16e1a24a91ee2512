#pragma once
// The surface a run leaves (surface.csv) and the rut the wheel left in it (results.rut_depth),
// model.md 10.
//
// surface.csv, at the end of a run: for every surface node (j = 0) its initial x, its x now, its
// displacement ux, uy (y down: uy > 0 is settlement) and its initial elevation y0 (y down: 0 on a
// flat surface, negative on a crest of an uneven one). Behind the wheel of a plastic soil at
// rest this is the permanent surface: the displacement has no elastic part to be taken out node
// by node (what elastic strain remains is held by residual stress). A column integral of the
// plastic strain was tried and dropped: under the wheel the plastic flow is a large horizontal
// shear, and the integral of eps_p,yy alone gave even the wrong sign.
//
// rut_depth: the mean uy of the surface nodes the wheel has left, those whose initial x lies in
// [x_touchdown + L, x_rear - L], with x_touchdown the wheel centre's x at the first contact,
// x_rear the rear end of the contact patch at the end (the centre's x when out of contact) and L
// the contact length at the end: one contact length at each end is left out, where the wheel
// came down and where it still presses. rut_depth_max: the largest settlement of a node of the
// same stretch.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/soil_model.hpp"

namespace wheelsoil {

struct SurfaceNodeState {
  double x0, x, ux, uy, y0;
};

std::vector<SurfaceNodeState> surface_state(const SoilModel& soil);

struct RutMeasure {
  double depth;      // mean settlement, m
  double deepest;    // largest settlement of a node, m
  double x_from, x_to;  // the stretch measured (initial x), m
  int nodes;         // surface nodes in it
};

// The rut over [x_touchdown + L, x_rear - L]; nothing when no surface node lies there.
std::optional<RutMeasure> measure_rut(const std::vector<SurfaceNodeState>& surface,
                                      double x_touchdown, double x_rear, double contact_length);

// Why measure_rut found nothing (results.rut_depth_missing), one sentence for the report.
std::string rut_missing_reason(double x_touchdown, double x_rear, double contact_length);

// What the settlement behind the wheel is (results.rut_kind): "rut" on a soil that yields (it
// stays), "residual depression" on an elastic or viscoelastic one (it recovers with time).
const char* rut_kind(bool plastic_soil);

// Writes surface.csv (atomically).
void write_surface_csv(const std::filesystem::path& file,
                       const std::vector<SurfaceNodeState>& surface);

}  // namespace wheelsoil
