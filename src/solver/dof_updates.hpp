#pragma once
// The updates of the degrees of freedom of the explicit integrators (model.md 2.5, (3.19)-(3.31)),
// over a run of n consecutive degrees of freedom of one block. Each degree of freedom is updated
// by itself, with the operations of the formulas in the order written, so the result does not
// depend on how the runs are cut (threads) or on the vector width (AVX2 where the processor has
// it: platform/multiversion.hpp).
#include <cstddef>

namespace wheelsoil {

// Central difference: the kick v_half += kick_dt a.
void kick_velocities(double* v_half, const double* a, double kick_dt, std::size_t n);

// Central difference: the drift d += dt v_half and the extrapolated integer-step velocity
// v = v_half + (dt / 2) a (3.25).
void drift_and_extrapolate(double* d, double* v, const double* v_half, const double* a, double dt,
                           std::size_t n);

// Newmark predictors (3.28)-(3.29): d~ = d + dt v + dt^2 (1 - 2 beta) a / 2 and
// v~ = v + dt (1 - gamma) a, written to v_pred and to v (the velocity the forces are evaluated at).
void newmark_predict(double* d, double* v, double* v_pred, const double* a, double dt, double beta,
                     double gamma, std::size_t n);

// Newmark correctors (3.30)-(3.31): d = d~ + beta dt^2 a, v = v~ + gamma dt a.
void newmark_correct(double* d, double* v, const double* v_pred, const double* a, double dt,
                     double beta, double gamma, std::size_t n);

}  // namespace wheelsoil
