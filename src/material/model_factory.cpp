#include "material/model_factory.hpp"

namespace wheelsoil {

std::unique_ptr<ConstitutiveModel> make_constitutive_model(const SoilModelParameters& p) {
  const ConstitutiveModelRegistration& model = constitutive_models().at(p.model, "soil model");
  return model.make(with_defaults(model.info, p.values));
}

}  // namespace wheelsoil
