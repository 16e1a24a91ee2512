#pragma once
// Dynamic relaxation (model.md 6.3, (4.48)-(4.96)): the orthogonal grid equations I = 0 are solved
// as the steady state of the fictitious dynamic problem m x'' + c x' = I, integrated with the
// central-difference scheme
//   x'^{1/2}   = I^0 dt / (2 m)                                        (4.80)
//   x'^{n+1/2} = ((m/dt - c/2) x'^{n-1/2} + I^n) / (m/dt + c/2)         (4.81)
//   x^{n+1}    = x^n + dt x'^{n+1/2}                                    (4.82)
// from the algebraic grid at rest. The fictitious mass of node (i, j) is
// m = alpha (1 + delta_ij^2) dt^2 (4.85), (4.96), which keeps the scheme stable for alpha >= 1
// whatever dt is (dt only rescales the velocities).
//
// Damping methods:
//   kinetic          undamped; the total kinetic energy KE = sum m x'.x' / 2 (4.93) is watched,
//                    and when it falls (a peak has passed) all velocities are set to zero and
//                    the step restarts with (4.80). What the thesis used for its results.
//   critical-cycle   critical damping c = 2 m omega_0 (4.88) with omega_0 = 2 pi / (N dt) from the
//                    iteration count N of one cycle of the undamped problem (4.89)-(4.90):
//                    c = 4 pi m / (N dt). The representative coordinate is the projection
//                    sum (x - x^0) . I^0 of the displacement on the initial residual, which the
//                    fundamental mode dominates; N is where it returns to its minimum.
//   critical-energy  c = pi m / (M dt) (4.91)-(4.92), M the iteration count to the first peak of
//                    the kinetic energy of the undamped problem.
//   damped           c = damping m with a given `damping` (1/time, in the units of dt).
// For the two critical methods the undamped estimation run starts from the initial grid and
// its iterations are counted in the total; the damped run then restarts from the initial grid.
//
// Convergence (model.md 6.3: "the largest change of a coordinate between iterations (or the largest
// residual) falls below the tolerance"), made a measure of the distance still to go: a change
// per iteration of `change` in the slowest mode, of frequency omega, is an amplitude of
// change / (omega dt); a residual r (the largest |I| dt^2 / m, twice the first step from rest
// (4.80)) is a static error r / (omega dt)^2. omega is the smallest Rayleigh quotient
// -dx.dI / (dx.m dx) of the steps so far (4 / dt^2 at the start, the stability bound), which
// tends to the slowest mode's. The run has converged when
//   max(change / (omega dt), r / (omega dt)^2) < tolerance x domain size (GridDomain::size).
// Measuring against the domain size makes the tolerance independent of the length unit; the
// scaling by omega makes the tolerance bound the distance to the converged grid, so that grids
// from different damping methods agree to a few tolerances. (The plain change criterion stops
// tens of tolerances short of the solution on the example domains, where omega dt ~ 0.05.)
#include <string>

#include "grid/orthogonal_grid.hpp"

namespace wheelsoil {

enum class RelaxationMethod { kinetic, critical_cycle, critical_energy, damped };
const char* relaxation_method_name(RelaxationMethod method);  // "kinetic", "critical-cycle", ...

struct RelaxationSettings {
  RelaxationMethod method = RelaxationMethod::kinetic;
  double tolerance = 1e-4;      // relative to the domain size
  double alpha = 1.0;           // mass-density safety factor (4.96), >= 1
  double dt = 1.0;              // fictitious time step
  int max_iterations = 100000;  // iterations (force evaluations) in all, estimation included
  double damping = 0.0;         // c / m for `damped`, 1/time
};

struct RelaxationResult {
  StructuredMesh mesh;
  bool converged = false;
  int iterations = 0;                 // iterations done, estimation run included
  int estimation_iterations = 0;      // of the undamped run of the critical methods
  double damping = 0.0;               // c / m used (0 for kinetic)
  double final_change = 0.0;          // largest coordinate change of the last iteration / size
  double final_residual = 0.0;        // largest |I| dt^2 / m / size at the final grid
  double final_error_estimate = 0.0;  // the convergence measure (see above) at the end
  double scale_factor = 0.0;          // S at the final grid
  int kinetic_energy_resets = 0;      // kinetic damping only
  std::string message;                // one line: how it ended (converged, or why not)
};

// Relaxes `grid` (normally the algebraic initial grid of OrthogonalGrid) to the orthogonal grid.
// Throws std::invalid_argument for settings out of range (tolerance <= 0, alpha < 1, dt <= 0,
// max_iterations < 0, damping < 0). Never throws for non-convergence: see `converged`, `message`.
RelaxationResult relax_grid(const OrthogonalGrid& grid, const RelaxationSettings& settings);

}  // namespace wheelsoil
