#include "wheel/rate_dependent_friction.hpp"

#include "wheel/mohr_coulomb_friction.hpp"

namespace wheelsoil {

namespace {

std::unique_ptr<FrictionLaw> make_rate_dependent(const ParameterValues& v) {
  return std::make_unique<RateDependentFriction>(v.number("friction"), v.number("adhesion"),
                                                 v.number("rate_A"), v.number("rate_v0"));
}

std::vector<ParameterKey> rate_dependent_keys() {
  std::vector<ParameterKey> keys = mohr_coulomb_keys();
  keys.push_back({.name = "rate_A",
                  .dimension = dimensions::pressure,
                  .fallback = 0.0,
                  .doc = "A of the rate term A ln(1 + v_s/v0), v_s the slip speed"});
  keys.push_back({.name = "rate_v0",
                  .dimension = dimensions::velocity,
                  .fallback = 1.0,
                  .range = Range::positive(),
                  .doc = "v0, the slip velocity scale of the rate term"});
  return keys;
}

// contact.law = "rate-dependent" and its [contact] keys.
const FrictionLawRegistrar registrar{
    {.info = {.name = "rate-dependent",
              .doc = "Mohr-Coulomb limit whose adhesion grows with the slip velocity: "
                     "sigma_t <= C_a + A ln(1 + |v_s|/v0) + mu sigma_n",
              .keys = rate_dependent_keys()},
     .make = make_rate_dependent}};

}  // namespace

}  // namespace wheelsoil
