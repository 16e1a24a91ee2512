#pragma once
// Recursive hereditary integral of the three-element viscoelastic model (model.md 3.2):
//   I(t) = int_{-inf}^{t} k(t - tau) eps(tau) dtau,  k(t) = (E2/eta1) exp(-t/T),
// advanced with the trapezoidal rule (3.47)-(3.50), exact for piecewise-linear strain up to
// O(dt^2):
//   I(t+dt) = exp(-dt/T) [ I(t) + (E2/eta1) eps(t) dt/2 ] + (E2/eta1) eps(t+dt) dt/2
#include <cmath>

namespace wheelsoil {

struct HereditaryStep {
  double decay;      // exp(-dt/T)
  double half_gain;  // (E2/eta1) dt / 2
  HereditaryStep(double dt, double relaxation_time, double e2_over_eta1)
      : decay(std::exp(-dt / relaxation_time)), half_gain(0.5 * e2_over_eta1 * dt) {}
  double advance(double integral, double strain_old, double strain_new) const {
    return decay * (integral + half_gain * strain_old) + half_gain * strain_new;
  }
};

}  // namespace wheelsoil
