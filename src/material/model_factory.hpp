#pragma once
// Construction of the constitutive model a scenario names, through the model registry.
#include <memory>
#include <string>

#include "material/constitutive_model.hpp"
#include "material/model_registry.hpp"
#include "parameters/parameter_values.hpp"

namespace wheelsoil {

struct SoilModelParameters {
  std::string model = "sls";  // a registered model (material/model_registry.hpp)
  ParameterValues values;     // its [soil] keys, SI; absent keys take the model's defaults
};

// Throws std::invalid_argument for a model that is not registered (naming those that are) or
// parameters the model refuses.
std::unique_ptr<ConstitutiveModel> make_constitutive_model(const SoilModelParameters& p);

}  // namespace wheelsoil
