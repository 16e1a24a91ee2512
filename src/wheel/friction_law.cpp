#include "wheel/friction_law.hpp"

namespace wheelsoil {

namespace {

ParameterValues law_values(const ContactParameters& c) {
  return with_defaults(friction_laws().at(c.friction_law, "friction law").info,
                       c.friction_parameters);
}

}  // namespace

std::unique_ptr<FrictionLaw> make_friction_law(const ContactParameters& c) {
  return friction_laws().at(c.friction_law, "friction law").make(law_values(c));
}

void copy_friction_law_fields(ContactParameters& c) {
  const ParameterValues v = law_values(c);
  c.friction = v.number("friction");
  c.adhesion = v.number("adhesion");
  c.law = c.friction_law == "rate-dependent" ? FrictionLawKind::rate_dependent
                                             : FrictionLawKind::mohr_coulomb;
  c.rate_a = v.contains("rate_A") ? v.number("rate_A") : ContactParameters{}.rate_a;
  c.rate_v0 = v.contains("rate_v0") ? v.number("rate_v0") : ContactParameters{}.rate_v0;
}

}  // namespace wheelsoil
