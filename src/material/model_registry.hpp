#pragma once
// The registry of the constitutive models, by the name `soil.model` gives. Each model registers
// itself in its own .cpp with its [soil] keys and a factory:
//   const ConstitutiveModelRegistrar registrar{{.info = {.name = ..., .doc = ..., .keys = ...},
//                                               .make = ...}};
#include "material/constitutive_model.hpp"
#include "parameters/component_registry.hpp"

namespace wheelsoil {

using ConstitutiveModelRegistration = FactoryRegistration<ConstitutiveModel>;
using ConstitutiveModelRegistry = Registry<ConstitutiveModelRegistration>;
using ConstitutiveModelRegistrar = Registrar<ConstitutiveModelRegistration>;

inline const ConstitutiveModelRegistry& constitutive_models() {
  return ConstitutiveModelRegistry::instance();
}

}  // namespace wheelsoil
