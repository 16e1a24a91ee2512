#include "wheel/friction_law.hpp"

namespace wheelsoil {

std::unique_ptr<FrictionLaw> make_friction_law(const ContactParameters& c) {
  const FrictionLawRegistration& law = friction_laws().at(c.friction_law, "friction law");
  return law.make(with_defaults(law.info, c.friction_parameters));
}

}  // namespace wheelsoil
