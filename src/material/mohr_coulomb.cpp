// soil.model = "mohr-coulomb": linear elastic, perfectly plastic Mohr-Coulomb with a tension
// cut-off (model.md 3.3.2), the return of material/mohr_coulomb_return.hpp.
#include "material/elastic_perfectly_plastic.hpp"
#include "material/model_registry.hpp"
#include "material/mohr_coulomb_return.hpp"
#include "material/yield_surface_keys.hpp"

namespace wheelsoil {

namespace {

std::unique_ptr<ConstitutiveModel> make_mohr_coulomb(const ParameterValues& v) {
  const double e = v.number("E"), nu = v.number("poisson");
  const IsotropicModuli moduli = isotropic_moduli(e, nu);
  return std::make_unique<ElasticPerfectlyPlastic<MohrCoulombReturn>>(
      "mohr-coulomb", e, nu, moduli, MohrCoulombReturn(read_yield_surface(v), moduli));
}

std::vector<ParameterKey> mohr_coulomb_keys() {
  std::vector<ParameterKey> keys = isotropic_elastic_keys();
  for (ParameterKey& k : yield_surface_keys()) keys.push_back(std::move(k));
  return keys;
}

const ConstitutiveModelRegistrar registrar{
    {.info = {.name = "mohr-coulomb",
              .doc = "linear elastic, perfectly plastic Mohr-Coulomb with a tension cut-off, "
                     "returned in principal stresses (model.md 3.3.2)",
              .keys = mohr_coulomb_keys()},
     .make = make_mohr_coulomb}};

}  // namespace

}  // namespace wheelsoil
