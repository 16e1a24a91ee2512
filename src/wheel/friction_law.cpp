#include "wheel/friction_law.hpp"

#include <stdexcept>

#include "wheel/mohr_coulomb_friction.hpp"
#include "wheel/rate_dependent_friction.hpp"

namespace wheelsoil {

std::unique_ptr<FrictionLaw> make_friction_law(const ContactParameters& c) {
  switch (c.law) {
    case FrictionLawKind::mohr_coulomb: return std::make_unique<MohrCoulombFriction>(c.friction, c.adhesion);
    case FrictionLawKind::rate_dependent:
      return std::make_unique<RateDependentFriction>(c.friction, c.adhesion, c.rate_a, c.rate_v0);
  }
  throw std::invalid_argument("unknown friction law");
}

}  // namespace wheelsoil
