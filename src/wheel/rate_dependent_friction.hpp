#pragma once
// Rate-dependent Mohr-Coulomb friction: the adhesion grows with the slip velocity,
//   |p_t| <= (C_a + A ln(1 + |v_s| / v_0)) l_i + mu p_n   (docs/model.md 5.3).
#include <cmath>

#include "wheel/friction_law.hpp"

namespace wheelsoil {

class RateDependentFriction final : public FrictionLaw {
 public:
  RateDependentFriction(double friction, double adhesion, double rate_a, double rate_v0)
      : friction_(friction), adhesion_(adhesion), rate_a_(rate_a), rate_v0_(rate_v0) {}
  std::string name() const override { return "rate-dependent"; }
  double friction_coefficient() const override { return friction_; }
  double strength(double slip_velocity) const override {
    return adhesion_ + rate_a_ * std::log(1.0 + std::abs(slip_velocity) / rate_v0_);
  }

 private:
  double friction_;  // mu, -
  double adhesion_;  // C_a, Pa
  double rate_a_;    // A, Pa
  double rate_v0_;   // v_0, m/s
};

}  // namespace wheelsoil
