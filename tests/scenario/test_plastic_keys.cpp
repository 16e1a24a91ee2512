// The [soil] keys of the elasto-plastic models (model.md 3.3, docs/scenario.md): angles in
// degrees as plain numbers or with a unit, the default word of the cut-off, the word-only cone
// match, and the cross-key checks, each refused with the file, the line, the key, the expectation
// and the finding.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "plastic.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlasticKeys, AnglesAreDegreesAndTheCutOffDefaultsToTheApex) {
  const Scenario s = parse_scenario(
      "[soil]\nmodel = \"mohr-coulomb\"\ncohesion = \"5 kPa\"\nfriction_angle = 30\n"
      "dilation_angle = \"0.1 rad\"\n",
      "plastic.toml");
  const ParameterValues& v = s.soil_model.values;
  EXPECT_DOUBLE_EQ(v.number("friction_angle"), 30 * kDeg);
  EXPECT_DOUBLE_EQ(v.number("dilation_angle"), 0.1);
  EXPECT_DOUBLE_EQ(v.number("cohesion"), 5e3);
  EXPECT_TRUE(v.is_word("tension_cutoff", "apex"));
  EXPECT_EQ(s.inputs["soil"]["tension_cutoff"].get<std::string>(), "apex");
  const Scenario dp = parse_scenario(
      "[soil]\nmodel = \"drucker-prager\"\nfriction_angle = 20\ntension_cutoff = \"1 kPa\"\n",
      "plastic.toml");
  EXPECT_TRUE(dp.soil_model.values.is_word("match", "plane-strain"));
  EXPECT_DOUBLE_EQ(dp.soil_model.values.number("tension_cutoff"), 1e3);
}

TEST(PlasticKeys, InconsistentOrMistypedValuesAreRefusedWithTheKey) {
  const std::string dilation = error_of(
      "[soil]\nmodel = \"mohr-coulomb\"\nfriction_angle = 20\ndilation_angle = 25\n");
  EXPECT_NE(dilation.find("plastic.toml:4: key 'soil.dilation_angle': expected at most friction_angle (20 deg"),
            std::string::npos) << dilation;
  EXPECT_NE(dilation.find("found 25 deg"), std::string::npos) << dilation;
  const std::string tresca = error_of("[soil]\nmodel = \"sls-mohr-coulomb\"\ncohesion = 0\n");
  EXPECT_NE(tresca.find("key 'soil.cohesion': expected > 0 when friction_angle = 0"), std::string::npos)
      << tresca;
  const std::string match = error_of("[soil]\nmodel = \"drucker-prager\"\nmatch = \"outr\"\n");
  EXPECT_NE(match.find("plastic.toml:3: key 'soil.match': expected one of plane-strain, outer, inner"),
            std::string::npos) << match;
  EXPECT_NE(match.find("did you mean \"outer\""), std::string::npos) << match;
  const std::string angle = error_of("[soil]\nmodel = \"mohr-coulomb\"\nfriction_angle = 95\n");
  EXPECT_NE(angle.find("key 'soil.friction_angle': expected a value in [0, 90) deg; found 95 deg"),
            std::string::npos) << angle;
  const std::string cutoff = error_of("[soil]\nmodel = \"mohr-coulomb\"\ntension_cutoff = \"top\"\n");
  EXPECT_NE(cutoff.find("\"apex\""), std::string::npos) << cutoff;
}

}  // namespace
}  // namespace wheelsoil
