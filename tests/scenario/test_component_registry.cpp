// The registries of the interchangeable parts (constitutive models, friction laws, boundary types,
// transmitting forms): every registrar in src/ is registered, in this test program and in the
// `wheelsoil` program (the linker may not drop one); a name is registered once; the scenario
// reader takes a part's keys from its registration, refuses the keys of the others and names the
// registered parts when a name is unknown.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "boundary/boundary_conditions.hpp"
#include "material/model_registry.hpp"
#include "scenario/input_error.hpp"
#include "scenario/registry_docs.hpp"
#include "scenario/scenario.hpp"
#include "wheel/friction_law.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

// The names registered by the registrars of src/, by registrar type: a registrar is a
// namespace-scope object "<Type>Registrar <name>{{.info = {.name = "<name>", ...".
std::map<std::string, std::set<std::string>> registrars_in_sources() {
  const std::regex registrar(
      R"re((ConstitutiveModel|FrictionLaw|BoundaryType|TransmittingForm)Registrar\s+\w+\s*\{\s*\{\s*\.info\s*=\s*\{\s*\.name\s*=\s*"([^"]+))re");
  std::map<std::string, std::set<std::string>> found;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(WHEELSOIL_SOURCE_DIR) / "src")) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string source = text.str();
    for (std::sregex_iterator m(source.begin(), source.end(), registrar), end; m != end; ++m)
      found[(*m)[1].str()].insert((*m)[2].str());
  }
  return found;
}

template <class Registry>
std::set<std::string> names_of(const Registry& registry) {
  const std::vector<std::string> names = registry.names();
  return {names.begin(), names.end()};
}

TEST(ComponentRegistry, EveryRegistrarOfTheSourcesIsRegistered) {
  std::map<std::string, std::set<std::string>> sources = registrars_in_sources();
  EXPECT_EQ(names_of(constitutive_models()), sources["ConstitutiveModel"]);
  EXPECT_EQ(names_of(friction_laws()), sources["FrictionLaw"]);
  EXPECT_EQ(names_of(boundary_types()), sources["BoundaryType"]);
  EXPECT_EQ(names_of(transmitting_forms()), sources["TransmittingForm"]);
  // The parts of today, so that a registrar written in another form is not silently missed.
  EXPECT_GE(sources["ConstitutiveModel"].size(), 2u);
  EXPECT_GE(sources["FrictionLaw"].size(), 2u);
  EXPECT_EQ(sources["BoundaryType"],
            (std::set<std::string>{"fixed", "free", "roller", "transmitting"}));
  EXPECT_EQ(sources["TransmittingForm"],
            (std::set<std::string>{"exact", "linear", "second-order"}));
}

TEST(ComponentRegistry, TheProgramHasEveryRegistration) {
  const fs::path out = fs::temp_directory_path() / "wheelsoil_test_registry_listing.txt";
  const std::string command = std::string(WHEELSOIL_BINARY) + " info --models > " + out.string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(out);
  std::stringstream listing;
  listing << in.rdbuf();
  EXPECT_EQ(listing.str(), registry_listing());
  for (const std::string& model : constitutive_models().names())
    EXPECT_NE(listing.str().find("  " + model + ": "), std::string::npos) << model;
  fs::remove(out);
}

struct TestEntry {
  ComponentInfo info;
};

TEST(ComponentRegistry, ANameIsRegisteredOnce) {
  Registry<TestEntry>& registry = Registry<TestEntry>::instance();
  if (!registry.find("once")) registry.add({{.name = "once", .doc = "a test entry"}});
  EXPECT_THROW(registry.add({{.name = "once", .doc = "the same name again"}}), std::logic_error);
  EXPECT_EQ(registry.names(), std::vector<std::string>{"once"});
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ComponentRegistry, AnUnknownNameListsTheRegisteredOnes) {
  const std::string m = error_of("[soil]\nmodel = \"clay\"\n");
  EXPECT_NE(m.find("bad.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("'soil.model'"), std::string::npos) << m;
  EXPECT_NE(m.find("found \"clay\""), std::string::npos) << m;
  for (const std::string& model : constitutive_models().names())
    EXPECT_NE(m.find(model), std::string::npos) << m;
  const std::string l = error_of("[contact]\nlaw = \"coulomb\"\n");
  EXPECT_NE(l.find("'contact.law'"), std::string::npos) << l;
  for (const std::string& law : friction_laws().names())
    EXPECT_NE(l.find(law), std::string::npos) << l;
  const std::string b = error_of("[boundaries]\nfront = \"absorbing\"\n");
  for (const std::string& type : boundary_types().names())
    EXPECT_NE(b.find(type), std::string::npos) << b;
}

// For each pair of parts of `infos`: a key of the second that the first lacks is refused with the
// first, naming the file, the line, the key, what would take it and what was found.
void expect_foreign_keys_refused(const std::string& section, const std::string& selector,
                                 const std::vector<const ComponentInfo*>& infos) {
  int refused = 0;
  for (const ComponentInfo* chosen : infos)
    for (const ComponentInfo* other : infos)
      for (const ParameterKey& k : other->keys) {
        if (chosen->find_key(k.name)) continue;
        const std::string m = error_of("[" + section + "]\n" + selector + " = \"" + chosen->name +
                                       "\"\n" + k.name + " = 1.0\n");
        SCOPED_TRACE(section + "." + k.name + " with " + chosen->name + ": " + m);
        EXPECT_NE(m.find("bad.toml:3"), std::string::npos);
        EXPECT_NE(m.find("'" + section + "." + k.name + "'"), std::string::npos);
        EXPECT_NE(m.find("only with " + selector + " = "), std::string::npos);
        EXPECT_NE(m.find("\"" + other->name + "\""), std::string::npos);
        EXPECT_NE(m.find("found " + selector + " = \"" + chosen->name + "\""), std::string::npos);
        ++refused;
      }
  EXPECT_GT(refused, 0) << "no key of one " << section << " part that another lacks";
}

TEST(ComponentRegistry, KeysOfAnotherModelOrLawAreRefused) {
  expect_foreign_keys_refused("soil", "model", constitutive_models().infos());
  expect_foreign_keys_refused("contact", "law", friction_laws().infos());
  EXPECT_NE(error_of("[soil]\nE = 1e7\n").find("only with model = \"drucker-prager\" or \"elastic\" or \"mohr-coulomb\""),
            std::string::npos);
  EXPECT_NE(error_of("[contact]\nrate_A = 2000\n").find("only with law = \"rate-dependent\""),
            std::string::npos);
}

TEST(ComponentRegistry, TheReaderTakesTheKeysOfTheChosenPart) {
  const Scenario s = parse_scenario(
      "[soil]\nmodel = \"elastic\"\nE = \"20 MPa\"\npoisson = 0.3\n"
      "[contact]\nlaw = \"rate-dependent\"\nrate_A = \"2 kPa\"\nadhesion = 1000\nfriction = 0.4\n",
      "keys.toml");
  EXPECT_EQ(s.soil_model.model, "elastic");
  EXPECT_DOUBLE_EQ(s.soil_model.values.number("E"), 20e6);
  EXPECT_DOUBLE_EQ(s.inputs["soil"]["E"].get<double>(), 20e6);
  EXPECT_FALSE(s.inputs["soil"].contains("E2"));
  EXPECT_EQ(s.contact.friction_law, "rate-dependent");
  EXPECT_DOUBLE_EQ(s.contact.friction_parameters.number("rate_A"), 2000.0);
  EXPECT_DOUBLE_EQ(s.contact.friction_parameters.number("rate_v0"), 1.0);  // the default
  EXPECT_DOUBLE_EQ(s.inputs["contact"]["rate_v0"].get<double>(), 1.0);
  EXPECT_EQ(make_constitutive_model(s.soil_model)->name(), "elastic");
  EXPECT_EQ(make_friction_law(s.contact)->name(), "rate-dependent");
  EXPECT_EQ(make_friction_law(s.contact)->friction_coefficient(), 0.4);
}

TEST(ComponentRegistry, AKeyTakesItsWordsOrAQuantity) {
  const Scenario iso = parse_scenario("[soil]\nshear_modulus = \"isotropic\"\n", "w.toml");
  EXPECT_TRUE(iso.soil_model.values.is_word("shear_modulus", "isotropic"));
  EXPECT_DOUBLE_EQ(parse_scenario("[soil]\nshear_modulus = \"300 psi\"\n", "w.toml")
                       .soil_model.values.number("shear_modulus"),
                   300 * 6894.757293168361);
  const std::string m = error_of("[soil]\nshear_modulus = \"isotropc\"\n");
  EXPECT_NE(m.find("bad.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("'soil.shear_modulus'"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a pressure or modulus"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean \"isotropic\""), std::string::npos) << m;
  EXPECT_NE(error_of("[soil]\nshear_modulus = \"300 kg\"\n").find("which is a mass"),
            std::string::npos);
}

TEST(ComponentRegistry, GeneratedMarkdownHasARowPerKey) {
  const std::string markdown = registry_markdown();
  for (const auto& [name, model] : constitutive_models().entries())
    for (const ParameterKey& k : model.info.keys)
      EXPECT_NE(markdown.find("| `soil." + k.name + "` | " + k.doc), std::string::npos) << k.name;
  for (const auto& [name, law] : friction_laws().entries())
    for (const ParameterKey& k : law.info.keys)
      EXPECT_NE(markdown.find("| `contact." + k.name + "` | " + k.doc), std::string::npos)
          << k.name;
  for (const std::string& type : boundary_types().names())
    EXPECT_NE(markdown.find("- `" + type + "`: "), std::string::npos) << type;
}

}  // namespace
}  // namespace wheelsoil
