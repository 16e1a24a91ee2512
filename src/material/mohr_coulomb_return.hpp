#pragma once
// Return mapping of perfectly plastic Mohr-Coulomb with a tension cut-off, in principal stresses
// (model.md 3.3.2; de Souza Neto, Peric & Owen 2008, ch. 8.2).
//
// Principal stresses sorted s1 >= s2 >= s3, tension positive. In this sextant the yield surface is
// the plane F13 and, on its edges, the planes of the neighbouring sextants:
//   F13 = (1 + sin phi) s1 - (1 - sin phi) s3 - 2 c cos phi      (main plane)
//   F23 = (1 + sin phi) s2 - (1 - sin phi) s3 - 2 c cos phi      (edge s1 = s2)
//   F12 = (1 + sin phi) s1 - (1 - sin phi) s2 - 2 c cos phi      (edge s2 = s3)
//   Ti  = s_i - T, i = 1..3                                      (tension cut-off, T < apex)
// The flow vectors are the gradients of the same planes with the dilation angle psi in place of
// phi (non-associated for psi < phi), and e_i for the cut-off (associated). The apex of the cone
// is s1 = s2 = s3 = c cot phi.
//
// Elasticity is isotropic and linear in principal space, D = (K - 2G/3) 1 x 1 + 2G I, so each
// return is closed-form: for a set of active planes, s = s_trial - sum_j dgamma_j D b_j with
// A dgamma = F(s_trial), A_ij = a_i . D b_j. The candidate sets are tried in a fixed order — one
// plane, then two (the edges), then three (the corners), then the apex — and the first one that is
// consistent (every dgamma >= 0 and every plane F <= 0, both to round-off) is taken. A fixed,
// finite list cannot loop (the round-off in choosing the region that makes some codes cycle), and
// a set whose matrix A is singular is never tried: at phi = 0 (Tresca) the apex does not exist,
// the three planes F13, F23, F12 are linearly dependent and no cot(phi) is ever formed.
#include <algorithm>
#include <array>
#include <cmath>

#include "material/principal_return.hpp"
#include "material/principal_stress.hpp"

namespace wheelsoil {

struct MohrCoulombSurface {
  double cohesion = 0.0;        // c, Pa, >= 0
  double friction_angle = 0.0;  // phi, rad, in [0, pi/2)
  double dilation_angle = 0.0;  // psi, rad, in [0, phi]
  // T, Pa: largest principal stress. A value at or above the apex c cot(phi), or infinity, leaves
  // the cone without a cut-off.
  double tension_cutoff = 1e300;
};

class MohrCoulombReturn {
 public:
  // Throws std::invalid_argument for parameters outside the ranges above or non-positive moduli.
  MohrCoulombReturn(const MohrCoulombSurface& surface, const IsotropicModuli& moduli);
  // Largest value of the yield planes (F13, and the cut-off when present) at sorted principal
  // stresses s (s[0] >= s[1] >= s[2]): <= 0 inside the elastic domain, Pa.
  double yield_function(const double s[3]) const;
  // Returns the sorted trial principal stresses to the surface.
  PrincipalReturn map(const double trial[3]) const;
  // True when map() would surely find the trial stress `a` elastic: the main plane and the
  // cut-off below half of map()'s round-off bound, from the extreme principal values alone (the
  // other planes lie below the main plane for sorted stresses). False says nothing: map() decides.
  bool surely_elastic(const PlaneTensor& a) const {
    double s1 = 0.0, s3 = 0.0;
    extreme_principal(a, s1, s3);
    const Plane& main = planes_[0];  // F13 = a0 s1 + a2 s3 - k
    const double f = std::max(main.a[0] * s1 + main.a[2] * s3 - main.k, s1 - cutoff_);
    // map()'s bound is kReturnRoundOff of the scale; the extreme values differ from its sorted
    // ones by a few 1e-16 of the scale, far inside the half of it kept here.
    return f <= 0.5 * kReturnRoundOff * std::max({std::abs(s1), std::abs(s3), largest_k_});
  }
  bool has_apex() const { return apex_; }        // phi > 0 and no cut-off below the apex
  double apex_stress() const { return apex_stress_; }  // c cot(phi), Pa (when has_apex)

 private:
  struct Plane {
    double a[3], db[3], k;  // F = a . s - k, D b
  };
  struct Candidate {
    int count = 0;
    int plane[3] = {0, 0, 0};
    double inverse[3][3] = {};  // A^-1
  };
  static constexpr int kMaxPlanes = 6;
  static constexpr int kMaxCandidates = 6 + 15 + 20;

  double plane_value(int i, const double s[3]) const;
  void add_candidates();
  // The stress of candidate c and whether it is consistent; `violation` measures how far it is
  // from being so (0 when consistent).
  bool try_candidate(const Candidate& c, const double trial[3], double scale, double out[3],
                     double& violation) const;

  IsotropicModuli moduli_;
  std::array<Plane, kMaxPlanes> planes_{};
  int plane_count_ = 0;
  std::array<Candidate, kMaxCandidates> candidates_{};
  int candidate_count_ = 0;
  bool apex_ = false;
  double apex_stress_ = 0.0;
  double cutoff_ = 1e300;     // the cut-off T, or no cut-off
  double largest_k_ = 0.0;    // max |k| of the planes, a floor of map()'s scale
};

}  // namespace wheelsoil
