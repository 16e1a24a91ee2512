// The registered constitutive models and friction laws build from their defaults and give the
// numbers of the classes they register: derived quantities of the models, the slip strength of the
// laws (bit for bit the formulas of docs/model.md 5.3).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "material/model_factory.hpp"
#include "material/standard_linear_solid.hpp"
#include "wheel/friction_law.hpp"

namespace wheelsoil {
namespace {

TEST(ModelRegistry, EveryModelBuildsFromItsDefaults) {
  ASSERT_GE(constitutive_models().names().size(), 2u);
  for (const auto& [name, model] : constitutive_models().entries()) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(model.info.doc.empty());
    for (const ParameterKey& k : model.info.keys) {
      EXPECT_TRUE(k.range.contains(k.fallback)) << k.name << " default outside its range";
      EXPECT_FALSE(k.doc.empty()) << k.name;
    }
    const std::unique_ptr<ConstitutiveModel> m = make_constitutive_model({name, {}});
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name(), name);
    EXPECT_GT(m->constrained_modulus(), 0.0);
    EXPECT_GT(m->shear_modulus(), 0.0);
    m->allocate_history(4);
  }
}

TEST(ModelRegistry, AnUnknownModelNamesTheRegisteredOnes) {
  try {
    make_constitutive_model({"clay", {}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("\"clay\""), std::string::npos) << m;
    for (const std::string& name : constitutive_models().names())
      EXPECT_NE(m.find(name), std::string::npos) << m;
  }
  ParameterValues foreign;
  foreign.set_number("E2", 1e7);
  EXPECT_THROW(make_constitutive_model({"elastic", foreign}), std::invalid_argument);
}

TEST(ModelRegistry, DerivedQuantitiesOfTheModels) {
  const std::unique_ptr<ConstitutiveModel> sls = make_constitutive_model({"sls", {}});
  const auto* concrete = dynamic_cast<const StandardLinearSolid*>(sls.get());
  ASSERT_NE(concrete, nullptr);
  const auto derived = sls->derived_quantities();
  ASSERT_EQ(derived.size(), 2u);
  EXPECT_EQ(derived[0].first, "relaxation_time");
  EXPECT_EQ(derived[0].second, concrete->relaxation_time());
  EXPECT_EQ(derived[1].first, "relaxed_modulus");
  EXPECT_EQ(derived[1].second, concrete->relaxed_modulus());
  // Soil A: T = eta1 / (E1 + E2) = 1 / (0.7 * 2) s, relaxed modulus E2 / 2.
  EXPECT_DOUBLE_EQ(derived[0].second, 1.0 / 1.4);
  EXPECT_TRUE(make_constitutive_model({"elastic", {}})->derived_quantities().empty());
}

TEST(FrictionLawRegistry, EveryLawBuildsFromItsDefaults) {
  ASSERT_GE(friction_laws().names().size(), 2u);
  for (const auto& [name, law] : friction_laws().entries()) {
    SCOPED_TRACE(name);
    ContactParameters c;
    c.friction_law = name;
    const std::unique_ptr<FrictionLaw> f = make_friction_law(c);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->name(), name);
    EXPECT_EQ(f->friction_coefficient(), 0.33);
    EXPECT_EQ(f->strength(0.0), 0.0);
    for (const ParameterKey& k : law.info.keys) EXPECT_TRUE(k.range.contains(k.fallback)) << k.name;
  }
  ContactParameters unknown;
  unknown.friction_law = "coulomb";
  EXPECT_THROW(make_friction_law(unknown), std::invalid_argument);
}

TEST(FrictionLawRegistry, StrengthIsTheFormulaBitForBit) {
  ContactParameters c;
  c.friction_law = "rate-dependent";
  c.friction_parameters.set_number("friction", 0.4);
  c.friction_parameters.set_number("adhesion", 1000.0);
  c.friction_parameters.set_number("rate_A", 2000.0);
  c.friction_parameters.set_number("rate_v0", 0.7);
  const std::unique_ptr<FrictionLaw> rate = make_friction_law(c);
  // The operands as the program has them at run time (no constant folding of the expected value).
  const double adhesion = c.friction_parameters.number("adhesion");
  const double rate_a = c.friction_parameters.number("rate_A");
  const double rate_v0 = c.friction_parameters.number("rate_v0");
  for (double v : {0.0, 1e-6, 0.3, -2.5, 42.4})
    EXPECT_EQ(rate->strength(v), adhesion + rate_a * std::log(1.0 + std::abs(v) / rate_v0)) << v;
  EXPECT_EQ(rate->friction_coefficient(), 0.4);

  ContactParameters mc;
  mc.friction_parameters.set_number("adhesion", 500.0);
  const std::unique_ptr<FrictionLaw> coulomb = make_friction_law(mc);
  EXPECT_EQ(coulomb->name(), "mohr-coulomb");
  for (double v : {0.0, 3.0, -7.0}) EXPECT_EQ(coulomb->strength(v), 500.0);
}

}  // namespace
}  // namespace wheelsoil
