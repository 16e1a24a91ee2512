#include "wheel/mohr_coulomb_friction.hpp"

namespace wheelsoil {

std::vector<ParameterKey> mohr_coulomb_keys() {
  return {{.name = "friction",
           .fallback = 0.33,
           .range = Range::non_negative(),
           .doc = "friction coefficient mu"},
          {.name = "adhesion",
           .dimension = dimensions::pressure,
           .fallback = 0.0,
           .range = Range::non_negative(),
           .doc = "adhesion C_a"}};
}

namespace {

std::unique_ptr<FrictionLaw> make_mohr_coulomb(const ParameterValues& v) {
  return std::make_unique<MohrCoulombFriction>(v.number("friction"), v.number("adhesion"));
}

// contact.law = "mohr-coulomb" and its [contact] keys.
const FrictionLawRegistrar registrar{
    {.info = {.name = "mohr-coulomb",
              .doc = "Mohr-Coulomb limit with adhesion: sigma_t <= C_a + mu sigma_n",
              .keys = mohr_coulomb_keys()},
     .make = make_mohr_coulomb}};

}  // namespace

}  // namespace wheelsoil
