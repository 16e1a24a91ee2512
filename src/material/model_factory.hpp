#pragma once
// Construction of constitutive models by name (the one place that lists them).
#include <memory>
#include <optional>
#include <string>

#include "material/constitutive_model.hpp"
#include "material/linear_elastic.hpp"
#include "material/standard_linear_solid.hpp"

namespace wheelsoil {

struct SoilModelParameters {
  std::string model = "sls";  // "sls" or "elastic"
  LinearElasticParameters elastic;
  StandardLinearSolidParameters sls;
};

std::unique_ptr<ConstitutiveModel> make_constitutive_model(const SoilModelParameters& p);

}  // namespace wheelsoil
