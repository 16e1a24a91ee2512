#include "grid/dynamic_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace wheelsoil {

namespace {

// The state of one relaxation run.
struct Relaxation {
  OrthogonalGrid grid;
  const RelaxationSettings& settings;
  double damping = 0.0;  // c / m
  std::vector<double> fx, fy, vx, vy, mass, dx, dy, previous_fx, previous_fy;
  double scale = 0.0;
  double change = 0.0;    // largest coordinate change of the last iteration, / size
  double residual = 0.0;  // largest |I| dt^2 / m at the current grid, / size
  double theta2 = 4.0;    // (omega dt)^2 of the slowest mode seen so far; 4 = the stability bound
  bool at_rest = true;
  bool moved = false;  // the grid moved since the last evaluation

  Relaxation(const OrthogonalGrid& g, const RelaxationSettings& s, double c_over_m)
      : grid(g), settings(s), damping(c_over_m) {
    const std::size_t n = grid.mesh().node_count();
    vx.assign(n, 0.0), vy.assign(n, 0.0), dx.assign(n, 0.0), dy.assign(n, 0.0), mass.assign(n, 0.0);
  }

  // Scale factor, masses (4.85) and forces at the current grid; the residual test quantity; and
  // the Rayleigh quotient (omega dt)^2 = -dx . dI / (dx . (m/dt^2) dx) of the last step, whose
  // smallest value tends to the slowest mode's as the motion settles into it.
  void evaluate() {
    previous_fx.swap(fx), previous_fy.swap(fy);
    scale = grid.scale_factor();
    grid.generalised_forces(scale, fx, fy);
    const StructuredMesh& m = grid.mesh();
    const double dt2 = settings.dt * settings.dt;
    residual = 0.0;
    double work = 0.0, inertia = 0.0;
    for (int j = 0; j <= m.jmax; ++j)
      for (int i = 0; i <= m.imax; ++i) {
        const std::size_t k = m.node(i, j);
        mass[k] = settings.alpha * (1.0 + std::pow(grid.delta(i, j, scale), 2)) * dt2;
        residual = std::max(residual, std::hypot(fx[k], fy[k]) * dt2 / mass[k]);
        if (moved) {
          work -= dx[k] * (fx[k] - previous_fx[k]) + dy[k] * (fy[k] - previous_fy[k]);
          inertia += mass[k] / dt2 * (dx[k] * dx[k] + dy[k] * dy[k]);
        }
      }
    residual /= grid.domain().size;
    if (moved && inertia > 0.0 && work > 0.0) theta2 = std::clamp(work / inertia, 1e-12, theta2);
    moved = false;
  }

  // Estimated distance to the static solution, / size: a mode of frequency omega moving at the
  // observed speed has amplitude change / (omega dt) (underdamped) or change / (rate dt) with the
  // slow overdamped rate; the residual stands for a static error r / (omega dt)^2.
  double error_estimate() const {
    const double theta = std::sqrt(theta2);
    const double d = damping * settings.dt;
    const double rate = d > 2.0 * theta ? 0.5 * d - std::sqrt(0.25 * d * d - theta2) : theta;
    return std::max(change / rate, residual / theta2);
  }

  bool converged() const { return error_estimate() < settings.tolerance; }

  // New velocities (4.80)/(4.81) with c = damping m. Returns the kinetic energy (4.93).
  double update_velocities() {
    const double dt = settings.dt;
    double kinetic = 0.0;
    const double keep = (1.0 / dt - 0.5 * damping) / (1.0 / dt + 0.5 * damping);
    for (std::size_t k = 0; k < mass.size(); ++k) {
      if (at_rest) {
        vx[k] = fx[k] * dt / (2.0 * mass[k]);
        vy[k] = fy[k] * dt / (2.0 * mass[k]);
      } else {
        const double push = 1.0 / (mass[k] * (1.0 / dt + 0.5 * damping));
        vx[k] = keep * vx[k] + push * fx[k];
        vy[k] = keep * vy[k] + push * fy[k];
      }
      kinetic += 0.5 * mass[k] * (vx[k] * vx[k] + vy[k] * vy[k]);
    }
    return kinetic;
  }

  void stop() {
    std::fill(vx.begin(), vx.end(), 0.0);
    std::fill(vy.begin(), vy.end(), 0.0);
    at_rest = true;
    change = 0.0;
  }

  // (4.82). Returns false when a coordinate is no longer finite.
  bool move() {
    for (std::size_t k = 0; k < mass.size(); ++k)
      dx[k] = settings.dt * vx[k], dy[k] = settings.dt * vy[k];
    change = grid.displace(dx, dy) / grid.domain().size;
    at_rest = false;
    moved = true;
    return std::isfinite(change);
  }
};

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// Undamped run from the initial grid to measure the fundamental period (4.89)-(4.92).
// Returns the damping c/m, or 0 when the run converged or no period was seen within
// `budget` iterations; `used` is the iteration count.
double estimate_critical_damping(const OrthogonalGrid& initial, const RelaxationSettings& settings,
                                 int budget, int& used, bool& converged_while_estimating) {
  Relaxation run(initial, settings, 0.0);
  const std::vector<double> x0 = initial.mesh().x, y0 = initial.mesh().y;
  run.evaluate();
  const std::vector<double> f0x = run.fx, f0y = run.fy;
  // Generalised displacement along the initial force; side nodes by their arc length.
  std::vector<double> ux(x0.size(), 0.0), uy(x0.size(), 0.0);
  double previous_projection = 0.0, previous_kinetic = 0.0;
  bool rising = true;  // projection still rising towards its first maximum
  converged_while_estimating = false;
  for (used = 0; used < budget; ++used) {
    if (run.converged()) {
      converged_while_estimating = true;
      return 0.0;
    }
    const double kinetic = run.update_velocities();
    if (settings.method == RelaxationMethod::critical_energy && used > 0 &&
        kinetic < previous_kinetic) {
      // First kinetic-energy peak after M = used iterations: a quarter of a cycle (4.91).
      used += 1;
      return std::numbers::pi / (double(used - 1) * settings.dt);
    }
    previous_kinetic = kinetic;
    if (!run.move()) return 0.0;
    double projection = 0.0;
    for (std::size_t k = 0; k < ux.size(); ++k) {
      ux[k] += run.dx[k], uy[k] += run.dy[k];
      projection += ux[k] * f0x[k] + uy[k] * f0y[k];
    }
    if (settings.method == RelaxationMethod::critical_cycle && used > 0) {
      if (rising && projection < previous_projection)
        rising = false;  // half a cycle
      else if (!rising && projection > previous_projection) {
        const int cycle = used;  // back at the minimum: one cycle N (4.89)
        used += 1;
        return 4.0 * std::numbers::pi / (double(cycle) * settings.dt);  // (4.90)
      }
    }
    previous_projection = projection;
    run.evaluate();
  }
  return 0.0;
}

// Phase 0: settings that cannot be relaxed are refused before any work.
void check_settings(const RelaxationSettings& settings) {
  if (!(settings.tolerance > 0.0))
    throw std::invalid_argument("relaxation tolerance must be positive");
  if (!(settings.alpha >= 1.0))
    throw std::invalid_argument("relaxation alpha must be >= 1 for stability (4.85), got " +
                                format_number(settings.alpha));
  if (!(settings.dt > 0.0)) throw std::invalid_argument("relaxation dt must be positive");
  if (settings.max_iterations < 0)
    throw std::invalid_argument("relaxation max_iterations must be >= 0");
  if (!(settings.damping >= 0.0)) throw std::invalid_argument("relaxation damping must be >= 0");
}

bool is_critical(RelaxationMethod method) {
  return method == RelaxationMethod::critical_cycle || method == RelaxationMethod::critical_energy;
}

// Phase 1: the damping c/m of the main run. The critical methods measure it with an undamped
// estimation run (its iterations go into result.estimation_iterations and `iteration`); nullopt
// when no period was seen, with `result` then the final answer (initial grid, message).
std::optional<double> choose_damping(const OrthogonalGrid& grid, const RelaxationSettings& settings,
                                     RelaxationResult& result, int& iteration) {
  if (settings.method == RelaxationMethod::damped) return settings.damping;
  if (!is_critical(settings.method)) return 0.0;
  Relaxation probe(grid, settings, 0.0);
  probe.evaluate();
  if (probe.converged()) return 0.0;
  bool estimated_converged = false;
  const double damping = estimate_critical_damping(
      grid, settings, settings.max_iterations, result.estimation_iterations, estimated_converged);
  iteration = result.estimation_iterations;
  if (damping != 0.0 || estimated_converged) return damping;
  result.mesh = grid.mesh();
  result.iterations = iteration;
  result.message = std::string("no period of the undamped problem found within ") +
                   std::to_string(settings.max_iterations) + " iterations (method " +
                   relaxation_method_name(settings.method) +
                   "); raise max_iterations or use kinetic";
  return std::nullopt;
}

// Phase 2: the damped (or kinetically damped) run from the initial grid until it converges,
// reaches max_iterations or diverges. Returns false when a coordinate became non-finite.
bool relax(Relaxation& run, const RelaxationSettings& settings, RelaxationResult& result,
           int& iteration) {
  run.evaluate();
  double previous_kinetic = 0.0;
  for (;;) {
    if (run.converged()) {
      result.converged = true;
      return true;
    }
    if (iteration >= settings.max_iterations) return true;
    ++iteration;
    const double kinetic = run.update_velocities();
    if (settings.method == RelaxationMethod::kinetic && !run.at_rest &&
        kinetic < previous_kinetic) {
      // Kinetic damping: the energy peak has passed, the grid is near the peak; stop it there.
      run.stop();
      previous_kinetic = 0.0;
      ++result.kinetic_energy_resets;
      continue;  // the grid did not move: forces and residual stay valid
    }
    previous_kinetic = kinetic;
    if (!run.move()) return false;
    run.evaluate();
  }
}

// Phase 3: the one-line account of how the run ended.
std::string outcome_message(const Relaxation& run, const RelaxationSettings& settings,
                            double damping, bool converged, bool finite, int iteration) {
  const std::string how =
      std::string("method ") + relaxation_method_name(settings.method) +
      (damping > 0.0 ? ", damping c/m = " + format_number(damping) : std::string()) +
      ", tolerance " + format_number(settings.tolerance);
  if (converged)
    return "converged after " + std::to_string(iteration) + " iterations (" + how + ")";
  if (!finite)
    return "diverged at iteration " + std::to_string(iteration) +
           ": a coordinate became non-finite (" + how + "); raise alpha";
  return "did not converge within max_iterations = " + std::to_string(settings.max_iterations) +
         " (" + how + "): estimated distance to the solution " +
         format_number(run.error_estimate()) + " of the domain size (largest change " +
         format_number(run.change) + ", largest residual " + format_number(run.residual) +
         "); raise max_iterations or the tolerance";
}

}  // namespace

const char* relaxation_method_name(RelaxationMethod method) {
  switch (method) {
    case RelaxationMethod::kinetic:
      return "kinetic";
    case RelaxationMethod::critical_cycle:
      return "critical-cycle";
    case RelaxationMethod::critical_energy:
      return "critical-energy";
    case RelaxationMethod::damped:
      return "damped";
  }
  return "?";
}

RelaxationResult relax_grid(const OrthogonalGrid& grid, const RelaxationSettings& settings) {
  check_settings(settings);
  RelaxationResult result;
  int iteration = 0;
  const std::optional<double> damping = choose_damping(grid, settings, result, iteration);
  if (!damping) return result;
  result.damping = *damping;

  Relaxation run(grid, settings, *damping);
  const bool finite = relax(run, settings, result, iteration);
  result.mesh = run.grid.mesh();
  result.iterations = iteration;
  result.final_change = run.change;
  result.final_residual = run.residual;
  result.final_error_estimate = run.error_estimate();
  result.scale_factor = run.scale;
  result.message = outcome_message(run, settings, *damping, result.converged, finite, iteration);
  return result;
}

}  // namespace wheelsoil
