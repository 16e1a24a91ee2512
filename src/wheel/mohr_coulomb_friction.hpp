#pragma once
// Mohr-Coulomb friction with adhesion: |p_t| <= C_a l_i + mu p_n (docs/model.md 5.3).
#include <vector>

#include "parameters/parameter_key.hpp"
#include "wheel/friction_law.hpp"

namespace wheelsoil {

class MohrCoulombFriction final : public FrictionLaw {
 public:
  MohrCoulombFriction(double friction, double adhesion)
      : friction_(friction), adhesion_(adhesion) {}
  std::string name() const override { return "mohr-coulomb"; }
  double friction_coefficient() const override { return friction_; }
  double strength(double) const override { return adhesion_; }

 private:
  double friction_;  // mu, -
  double adhesion_;  // C_a, Pa
};

// The [contact] keys of the Mohr-Coulomb limit, `friction` (mu) and `adhesion` (C_a), which the
// laws that extend it read too.
std::vector<ParameterKey> mohr_coulomb_keys();

}  // namespace wheelsoil
