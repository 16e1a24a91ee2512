#pragma once
// Grid files (model.md 6.4) and the grid generator's entry points.
//
//   [grid]                 nodes_x, nodes_y (>= 3; default 22, 12), line_packing_x, line_packing_y (0)
//   [boundary.surface]     j = 0, from the rear to the front
//   [boundary.front]       i = imax    (front, bottom and rear may run either way round;
//   [boundary.bottom]      j = jmax     their ends must meet the corners)
//   [boundary.rear]        i = 0
//       type = "line"      from = [x, y], to = [x, y]
//       type = "sinusoid"  from, to, amplitude (m), waves
//       type = "arc"       center = [x, y], radius (m), from_deg, to_deg
//       type = "polyline"  points = [[x, y], ...]
//       type = "profile"   file = "surface.csv" (columns x, y; relative to the grid file)
//   [relaxation]           method = "kinetic" | "critical-cycle" | "critical-energy" | "damped",
//                          tolerance (1e-4, relative to the domain size), alpha (1), dt (1),
//                          max_iterations (100000), damping (c/m, only and required for "damped")
//
// The tables are read with the scenario's TableReader, so lengths may carry units ("30 cm") and
// every error is a GridInputError whose message names the file, the line, the key, what was
// expected and what was found ("grid.toml:3: key 'grid.nodes_x': expected ...; found ...");
// unknown keys are errors with a "did you mean" hint.
#include <toml++/toml.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "grid/dynamic_relaxation.hpp"
#include "grid/grid_domain.hpp"
#include "mesh/grid_quality.hpp"
#include "mesh/structured_mesh.hpp"
#include "scenario/input_error.hpp"

namespace wheelsoil {

// Bad grid input (exit status 2 of `wheelsoil grid`): an InputError of a grid file or of a
// scenario's surface curve.
class GridInputError : public InputError {
 public:
  using InputError::InputError;
};

struct GridSpec {
  int nodes_x = 22;        // grid lines along i, i = 0..nodes_x-1
  int nodes_y = 12;        // grid lines along j, j = 0 is the surface
  double line_packing_x = 0.0;  // sinh intensity factor B per grid line along i (0 = uniform), model.md 6.1
  double line_packing_y = 0.0;  // the same along j, packing toward the surface
  GridDomain domain;       // the four sides, oriented and checked
  RelaxationSettings relaxation;
  std::filesystem::path source_file;  // for messages; relative profile files are read beside it
};

struct GridResult {
  StructuredMesh mesh;  // node n = j*(imax+1) + i, j = 0 the surface, y down
  bool converged = false;
  int iterations = 0;             // relaxation iterations, estimation run included
  double final_change = 0.0;      // largest coordinate change of the last iteration / domain size
  double final_residual = 0.0;    // largest residual as a displacement / domain size
  double scale_factor = 0.0;      // S of the final grid (4.44)-(4.47)
  double damping = 0.0;           // c/m used by the damped methods, 1/time
  int estimation_iterations = 0;  // undamped run of the critical methods
  GridQuality quality;
  std::string message;  // "converged after N iterations (...)" or why it did not
};

// Reads a grid file's root table (model.md 6.4). `source_file` names the file in messages and is the
// base of relative profile paths. Throws GridInputError.
GridSpec read_grid_spec(const toml::table& table, const std::filesystem::path& source_file);

// Parses and reads a grid file. Throws GridInputError (also when the file cannot be read or is
// not valid TOML).
GridSpec load_grid_file(const std::filesystem::path& path);

// The grid of a scenario's `[domain]` with an uneven surface (model.md 6.4, 9): the rectangle
// [0, length] x [0, depth] (y down) whose surface side is the curve in `surface_curve` (the curve
// keys of model.md 6.4: type, from, to, ...; it must run from x = 0 to x = length above y = depth),
// straight rear x = 0, front x = length and bottom y = depth, relaxed with the default
// RelaxationSettings (change spec.relaxation before generate_grid to tune). Errors name
// `source_file` and the keys as `domain.surface.<key>`. Throws GridInputError.
GridSpec grid_spec_for_surface(double length, double depth, int nodes_x, int nodes_y,
                               double line_packing_x, double line_packing_y, const toml::table& surface_curve,
                               const std::filesystem::path& source_file);

// The surface curve of a window that follows the wheel (model.md 2.11, 6.5): the curve keys of
// `surface_curve` as for grid_spec_for_surface, the curve running from x = 0 to at least
// `runway_end` (m). Errors name `source_file` and the keys. Throws GridInputError.
BoundaryCurve runway_surface_curve(double element_length, double runway_end, const toml::table& surface_curve,
                                   const std::filesystem::path& source_file);

// Generates the grid: algebraic initial grid, dynamic relaxation, quality. Does not throw for
// non-convergence (check `converged`; `message` says why); throws GridInputError for a spec
// that cannot be relaxed (fewer than 3 grid lines, bad relaxation settings).
GridResult generate_grid(const GridSpec& spec);

}  // namespace wheelsoil
