#pragma once
// Boundary conditions of the four sides of the soil domain (model.md 4).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "parameters/component_registry.hpp"

namespace wheelsoil {

enum class BoundarySide {
  surface = 0,
  bottom = 1,
  rear = 2,
  front = 3
};  // j = 0, j = jmax, i = 0, i = imax
inline constexpr std::array<BoundarySide, 4> kAllSides{BoundarySide::surface, BoundarySide::bottom,
                                                       BoundarySide::rear, BoundarySide::front};
const char* boundary_side_name(BoundarySide side);

enum class BoundaryType {
  free,          // zero traction, optional surface load (4.2)
  fixed,         // both displacement components zero (4.3)
  roller,        // normal component zero, tangential free (4.3); sides are axis-aligned here
  transmitting,  // convective viscous non-reflecting boundary (4.4)
};

// Forms of the transmitting boundary traction (model.md 4.4), for outward normal velocity vn:
//   exact:        sigma_n = -rho c_d vn / (1 - vn/c_d)
//   second-order: sigma_n = -rho c_d vn - rho vn^2    (the thesis's choice, (3.95)-(3.98))
//   linear:       sigma_n = -rho c_d vn              (Lysmer & Kuhlemeyer 1969)
// and the same with c_s and the tangential velocity vt for sigma_t.
enum class TransmittingForm { linear, second_order, exact };

// A uniform pressure on a strip of the surface (model.md 4.2), in time either a step (pressure
// from t_start to t_end) or, when `history` is not empty, piecewise linear through its points.
struct SurfaceLoad {
  bool enabled = false;
  double pressure = 0.0;  // Pa, positive pushes into the soil
  double x_min = -1e300;  // m, loaded strip (initial x of the surface)
  double x_max = 1e300;
  double t_start = 0.0;  // s, step on
  double t_end = 1e300;  // s, step off
  // Points (t in s, p in Pa) with strictly increasing t; when not empty they replace pressure,
  // t_start and t_end.
  std::vector<std::array<double, 2>> history;

  // The pressure of the load at time t, Pa; 0 when the load is not enabled.
  // With a history: linear between neighbouring points, exactly p_k at t_k; before the first
  // point the first pressure and after the last point the last pressure. Holding the end values
  // keeps the load continuous in time (no step that the points do not show) and a load that has
  // been applied stays applied, as a user who ends a ramp at p expects; a history that takes the
  // load off ends with a point [t, 0]. (The scenario reader refuses a history whose first point
  // is after t = 0 at a nonzero pressure, which the hold would apply from t = 0.)
  // Without a history: `pressure` for t_start <= t < t_end, 0 outside (a step).
  double pressure_at(double t) const;
  // Whether the load pushes at time t (enabled, and a nonzero pressure at t).
  bool active(double t) const { return pressure_at(t) != 0.0; }
};

struct BoundaryConditions {
  // Default domain: free surface on top, transmitting rear, front and bottom (model.md 4.4).
  std::array<BoundaryType, 4> type{BoundaryType::free, BoundaryType::transmitting,
                                   BoundaryType::transmitting, BoundaryType::transmitting};
  TransmittingForm transmitting = TransmittingForm::second_order;
  SurfaceLoad surface_load;
  // Depth below y = 0 of a firm stratum under a transmitting bottom, m (model.md 4.5): the
  // bottom's dashpots act in parallel with the static stiffness of the soil layer between the
  // bottom and the stratum (boundary/firm_base.hpp). Nothing: the source's pure dashpot (the
  // kernel's default; a scenario that names none gets kDefaultFirmBaseDepth).
  std::optional<double> firm_base_depth;
  BoundaryType& operator[](BoundarySide s) { return type[std::size_t(s)]; }
  BoundaryType operator[](BoundarySide s) const { return type[std::size_t(s)]; }
};

// The registries of the boundary types and of the forms of the transmitting boundary, by the
// words of [boundaries]; boundary_conditions.cpp registers them with their descriptions.
struct BoundaryTypeRegistration {
  ComponentInfo info;  // no keys of its own
  BoundaryType type;
};
struct TransmittingFormRegistration {
  ComponentInfo info;  // no keys of its own
  TransmittingForm form;
};
using BoundaryTypeRegistry = Registry<BoundaryTypeRegistration>;
using TransmittingFormRegistry = Registry<TransmittingFormRegistration>;
inline const BoundaryTypeRegistry& boundary_types() {
  return BoundaryTypeRegistry::instance();
}
inline const TransmittingFormRegistry& transmitting_forms() {
  return TransmittingFormRegistry::instance();
}

BoundaryType parse_boundary_type(const std::string& word);          // throws std::invalid_argument
TransmittingForm parse_transmitting_form(const std::string& word);  // throws std::invalid_argument
const char* to_string(BoundaryType type);
const char* to_string(TransmittingForm form);

}  // namespace wheelsoil
