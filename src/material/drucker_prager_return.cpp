#include "material/drucker_prager_return.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wheelsoil {

namespace {

// Relative round-off bound of the admissibility test (see mohr_coulomb_return.cpp).
constexpr double kTolerance = kReturnRoundOff;

struct Split {
  double p, dev[3], root_j2;
};
Split split(const double s[3]) {
  Split r;
  r.p = (s[0] + s[1] + s[2]) / 3.0;
  for (int d = 0; d < 3; ++d) r.dev[d] = s[d] - r.p;
  r.root_j2 = std::sqrt(0.5 * (r.dev[0] * r.dev[0] + r.dev[1] * r.dev[1] + r.dev[2] * r.dev[2]));
  return r;
}

}  // namespace

DruckerPragerCone match_cone(DruckerPragerMatch match, double phi, double psi) {
  auto factors = [&](double angle, double& slope, double& cohesion_factor) {
    const double sqrt3 = std::sqrt(3.0);
    switch (match) {
      case DruckerPragerMatch::plane_strain: {
        const double t = std::tan(angle), root = std::sqrt(9.0 + 12.0 * t * t);
        slope = 3.0 * t / root, cohesion_factor = 3.0 / root;
        return;
      }
      case DruckerPragerMatch::outer:
        slope = 6.0 * std::sin(angle) / (sqrt3 * (3.0 - std::sin(angle)));
        cohesion_factor = 6.0 * std::cos(angle) / (sqrt3 * (3.0 - std::sin(angle)));
        return;
      case DruckerPragerMatch::inner:
        slope = 6.0 * std::sin(angle) / (sqrt3 * (3.0 + std::sin(angle)));
        cohesion_factor = 6.0 * std::cos(angle) / (sqrt3 * (3.0 + std::sin(angle)));
        return;
    }
  };
  DruckerPragerCone c;
  double unused = 0.0;
  factors(phi, c.eta, c.xi);
  factors(psi, c.eta_bar, unused);
  return c;
}

DruckerPragerReturn::DruckerPragerReturn(const MohrCoulombSurface& s, DruckerPragerMatch match,
                                         const IsotropicModuli& m)
    : moduli_(m), cohesion_(s.cohesion) {
  const MohrCoulombReturn checked(s, m);  // the same parameter checks as Mohr-Coulomb
  cone_ = match_cone(match, s.friction_angle, s.dilation_angle);
  const double apex = cone_.eta > 0.0 ? cone_.xi * s.cohesion / cone_.eta
                                      : std::numeric_limits<double>::infinity();
  const bool cutoff = s.tension_cutoff < apex && s.tension_cutoff < 1e299;
  if (cutoff) cutoff_ = s.tension_cutoff;
  apex_ = !cutoff && cone_.eta > 0.0;
  apex_stress_ = apex_ ? apex : 0.0;
}

double DruckerPragerReturn::yield_function(const double s[3]) const {
  const Split t = split(s);
  const double f = t.root_j2 + cone_.eta * t.p - cone_.xi * cohesion_;
  return cutoff_ < 1e299 ? std::max(f, t.p - cutoff_) : f;
}

PrincipalReturn DruckerPragerReturn::map(const double trial[3]) const {
  PrincipalReturn r;
  for (int d = 0; d < 3; ++d) r.stress[d] = trial[d], r.plastic_strain[d] = 0.0;
  const Split t = split(trial);
  const double k = moduli_.bulk, g = moduli_.shear;
  const double scale = std::max({std::abs(t.p), t.root_j2, cone_.xi * cohesion_});
  if (!(scale > 0.0) || yield_function(trial) <= kTolerance * scale) return r;
  const double f = t.root_j2 + cone_.eta * t.p - cone_.xi * cohesion_;
  auto set = [&](double p, double root_j2, ReturnRegion region) {
    const double factor = t.root_j2 > 0.0 ? root_j2 / t.root_j2 : 0.0;
    for (int d = 0; d < 3; ++d) r.stress[d] = p + factor * t.dev[d];
    r.region = region;
  };
  // Cone.
  const double dgamma = f / (g + k * cone_.eta * cone_.eta_bar);
  const double cone_p = t.p - k * cone_.eta_bar * dgamma;
  if (f > 0.0 && g * dgamma <= t.root_j2 && cone_p <= cutoff_) {
    set(cone_p, t.root_j2 - g * dgamma, ReturnRegion::plane);
  } else if (cutoff_ < 1e299) {
    const double limit = cone_.xi * cohesion_ - cone_.eta * cutoff_;  // sqrt(J2) on the cut-off
    if (t.root_j2 <= limit)
      set(cutoff_, t.root_j2, ReturnRegion::plane);  // cut-off alone
    else
      set(cutoff_, limit, ReturnRegion::edge);  // corner of cone and cut-off
  } else {
    set(apex_stress_, 0.0, ReturnRegion::apex);  // apex (eta > 0 here: the cylinder has no apex)
  }
  set_plastic_strain(moduli_, trial, r);
  return r;
}

}  // namespace wheelsoil
