#pragma once
// Return mapping of perfectly plastic Drucker-Prager with a tension cut-off on the mean stress
// (model.md 3.3.3; de Souza Neto, Peric & Owen 2008, ch. 8.3), in principal stresses.
//
// Tension positive, p = (s1 + s2 + s3)/3, J2 = s:s/2 of the deviator s:
//   F = sqrt(J2) + eta p - xi c,   flow potential sqrt(J2) + eta_bar p,
//   cut-off p <= T (T below the apex xi c / eta; associated, volumetric flow).
// The cone is matched to Mohr-Coulomb (phi, and psi for eta_bar):
//   plane-strain: eta = 3 tan(phi) / sqrt(9 + 12 tan^2 phi),  xi = 3 / sqrt(9 + 12 tan^2 phi)
//   outer:        eta = 6 sin(phi) / (sqrt(3) (3 - sin phi)), xi = 6 cos(phi) / (sqrt(3) (3 - sin phi))
//   inner:        eta = 6 sin(phi) / (sqrt(3) (3 + sin phi)), xi = 6 cos(phi) / (sqrt(3) (3 + sin phi))
// Returns (closed-form, perfectly plastic), tried in this order:
//   cone:   dgamma = F_trial / (G + K eta eta_bar), s = s_trial (1 - G dgamma / sqrt(J2_trial)),
//           p = p_trial - K eta_bar dgamma; valid while G dgamma <= sqrt(J2_trial) and p <= T;
//   cut-off: p = T, s = s_trial, valid while F(p = T, s_trial) <= 0;
//   corner:  p = T, sqrt(J2) = xi c - eta T (cone and cut-off both active);
//   apex:    p = xi c / eta, s = 0 (no cut-off below the apex, phi > 0).
// At phi = 0 the cone is von Mises' cylinder, which has no apex, and no division by eta occurs.
#include <algorithm>
#include <cmath>

#include "material/mohr_coulomb_return.hpp"
#include "material/principal_return.hpp"
#include "material/principal_stress.hpp"

namespace wheelsoil {

enum class DruckerPragerMatch { plane_strain, outer, inner };

struct DruckerPragerCone {
  double eta = 0.0, eta_bar = 0.0, xi = 0.0;
};
// The cone matched to Mohr-Coulomb friction angle phi and dilation angle psi (rad).
DruckerPragerCone match_cone(DruckerPragerMatch match, double phi, double psi);

class DruckerPragerReturn {
 public:
  // The same surface parameters as Mohr-Coulomb (the tension cut-off acts on the mean stress);
  // throws std::invalid_argument for values out of range.
  DruckerPragerReturn(const MohrCoulombSurface& surface, DruckerPragerMatch match,
                      const IsotropicModuli& moduli);
  double yield_function(const double s[3]) const;  // cone (and cut-off when present), Pa
  PrincipalReturn map(const double trial[3]) const;
  // True when map() would surely find the trial stress `a` elastic (its invariants from the
  // tensor, below half of map()'s round-off bound); false says nothing: map() decides.
  bool surely_elastic(const PlaneTensor& a) const {
    const double p = (a.xx + a.yy + a.zz) / 3.0, dxx = a.xx - p, dyy = a.yy - p, dzz = a.zz - p;
    const double root_j2 = std::sqrt(0.5 * (dxx * dxx + dyy * dyy + dzz * dzz) + a.xy * a.xy);
    const double f = std::max(root_j2 + cone_.eta * p - cone_.xi * cohesion_, p - cutoff_);
    // The invariants of the tensor and of its sorted principal values differ by a few 1e-16 of
    // the scale, far inside the half of map()'s bound kept here.
    return f <= 0.5 * kReturnRoundOff * std::max({std::abs(p), root_j2, cone_.xi * cohesion_});
  }
  const DruckerPragerCone& cone() const { return cone_; }
  bool has_apex() const { return apex_; }
  double apex_stress() const { return apex_stress_; }  // xi c / eta, Pa

 private:
  IsotropicModuli moduli_;
  DruckerPragerCone cone_;
  double cohesion_ = 0.0;
  double cutoff_ = 1e300;  // T, or no cut-off
  bool apex_ = false;
  double apex_stress_ = 0.0;
};

}  // namespace wheelsoil
