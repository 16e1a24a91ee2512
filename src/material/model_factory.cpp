#include "material/model_factory.hpp"

#include <stdexcept>

namespace wheelsoil {

std::unique_ptr<ConstitutiveModel> make_constitutive_model(const SoilModelParameters& p) {
  if (p.model == "sls") return std::make_unique<StandardLinearSolid>(p.sls);
  if (p.model == "elastic") return std::make_unique<LinearElastic>(p.elastic);
  throw std::invalid_argument("expected soil model sls or elastic; found \"" + p.model + "\"");
}

}  // namespace wheelsoil
