// soil.model = "drucker-prager": linear elastic, perfectly plastic Drucker-Prager matched to the
// Mohr-Coulomb parameters (model.md 3.3.3), the return of material/drucker_prager_return.hpp.
#include "material/drucker_prager_return.hpp"
#include "material/elastic_perfectly_plastic.hpp"
#include "material/model_registry.hpp"
#include "material/yield_surface_keys.hpp"

namespace wheelsoil {

namespace {

std::unique_ptr<ConstitutiveModel> make_drucker_prager(const ParameterValues& v) {
  const double e = v.number("E"), nu = v.number("poisson");
  const IsotropicModuli moduli = isotropic_moduli(e, nu);
  const DruckerPragerMatch match = v.is_word("match", "outer")   ? DruckerPragerMatch::outer
                                   : v.is_word("match", "inner") ? DruckerPragerMatch::inner
                                                                 : DruckerPragerMatch::plane_strain;
  return std::make_unique<ElasticPerfectlyPlastic<DruckerPragerReturn>>(
      "drucker-prager", e, nu, moduli, DruckerPragerReturn(read_yield_surface(v), match, moduli));
}

std::vector<ParameterKey> drucker_prager_keys() {
  std::vector<ParameterKey> keys = isotropic_elastic_keys();
  for (ParameterKey& k : yield_surface_keys()) keys.push_back(std::move(k));
  keys.push_back({.name = "match",
                  .doc = "cone matched to Mohr-Coulomb: \"plane-strain\" (the same plane-strain "
                         "collapse load), \"outer\" (compression meridian) or \"inner\" (extension)",
                  .words = {"plane-strain", "outer", "inner"},
                  .default_word = "plane-strain",
                  .words_only = true});
  return keys;
}

const ConstitutiveModelRegistrar registrar{
    {.info = {.name = "drucker-prager",
              .doc = "linear elastic, perfectly plastic Drucker-Prager cone matched to Mohr-Coulomb, "
                     "with apex return and a cut-off of the mean stress (model.md 3.3.3)",
              .keys = drucker_prager_keys()},
     .make = make_drucker_prager}};

}  // namespace

}  // namespace wheelsoil
