#include "material/linear_elastic.hpp"

#include <stdexcept>

#include "material/model_registry.hpp"

namespace wheelsoil {

LinearElastic::LinearElastic(const LinearElasticParameters& p) {
  if (!(p.youngs_modulus > 0.0)) throw std::invalid_argument("Young's modulus must be positive");
  if (!(p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5))
    throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  law_ = PlaneStrainElasticity(p.youngs_modulus, p.poisson_ratio);
}

void LinearElastic::update_stress(const StrainIncrementBlock& b, ElementFields& f) {
  law_.add_increments(f, b.begin, b.end, b.dexx, b.deyy, b.dexy);
}

namespace {

std::unique_ptr<ConstitutiveModel> make_linear_elastic(const ParameterValues& v) {
  return std::make_unique<LinearElastic>(
      LinearElasticParameters{v.number("E"), v.number("poisson")});
}

// soil.model = "elastic" and its [soil] keys; the defaults are soil A's instantaneous moduli.
const ConstitutiveModelRegistrar registrar{
    {.info = {.name = "elastic",
              .doc = "linear elastic plane strain (model.md 3.1)",
              .keys = {{.name = "E",
                        .dimension = dimensions::pressure,
                        .fallback = LinearElasticParameters{}.youngs_modulus,
                        .range = Range::positive(),
                        .doc = "Young's modulus E (soil A's E2, 1600 psi)"},
                       {.name = "poisson",
                        .fallback = LinearElasticParameters{}.poisson_ratio,
                        .range = Range{-1.0, 0.5, false, false},
                        .doc = "Poisson's ratio nu"}}},
     .make = make_linear_elastic}};

}  // namespace

}  // namespace wheelsoil
