#include "solver/dof_updates.hpp"

#include "platform/multiversion.hpp"

namespace wheelsoil {

WHEELSOIL_MULTIVERSION
void kick_velocities(double* v_half, const double* a, double kick_dt, std::size_t n) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t i = 0; i < n; ++i) v_half[i] += kick_dt * a[i];
}

WHEELSOIL_MULTIVERSION
void drift_and_extrapolate(double* d, double* v, const double* v_half, const double* a, double dt,
                           std::size_t n) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t i = 0; i < n; ++i) {
    d[i] += dt * v_half[i];
    v[i] = v_half[i] + 0.5 * dt * a[i];
  }
}

WHEELSOIL_MULTIVERSION
void newmark_predict(double* d, double* v, double* v_pred, const double* a, double dt, double beta,
                     double gamma, std::size_t n) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t i = 0; i < n; ++i) {
    d[i] += dt * v[i] + 0.5 * dt * dt * (1.0 - 2.0 * beta) * a[i];
    v_pred[i] = v[i] + dt * (1.0 - gamma) * a[i];
    v[i] = v_pred[i];
  }
}

WHEELSOIL_MULTIVERSION
void newmark_correct(double* d, double* v, const double* v_pred, const double* a, double dt,
                     double beta, double gamma, std::size_t n) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t i = 0; i < n; ++i) {
    d[i] += beta * dt * dt * a[i];
    v[i] = v_pred[i] + gamma * dt * a[i];
  }
}

}  // namespace wheelsoil
