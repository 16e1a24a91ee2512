// Scenario reader (model.md 9, 12): unit conversions against known factors, each kind of bad input
// (an InputError naming the key and the line), --set overrides, and via the binary: bad input
// exits 2 and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "parameters/units.hpp"
#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;
namespace D = dimensions;

// Exact definitions: 1 in = 0.0254 m, 1 lb = 0.45359237 kg, g_n = 9.80665 m/s^2.
constexpr double kInch = 0.0254, kFoot = 0.3048, kPound = 0.45359237, kGn = 9.80665;
constexpr double kLbf = kPound * kGn;            // 4.4482216152605 N
constexpr double kPsi = kLbf / (kInch * kInch);  // 6894.757 Pa

double si(const std::string& text, Dimension expected) {
  const Quantity q = parse_quantity(text);
  EXPECT_EQ(q.dimension, expected) << text << " is " << q.dimension.describe();
  return q.value_si;
}

TEST(Units, KnownFactors) {
  EXPECT_DOUBLE_EQ(si("23 in", D::length), 23 * kInch);  // 0.5842 m, the reference tire
  EXPECT_DOUBLE_EQ(si("12 ft", D::length), 12 * kFoot);
  EXPECT_DOUBLE_EQ(si("9300 lbf", D::force), 9300 * kLbf);
  EXPECT_NEAR(si("9300 lbf", D::force), 41368.46, 0.01);
  EXPECT_DOUBLE_EQ(si("80 psi", D::pressure), 80 * kPsi);
  EXPECT_NEAR(si("1600 psi", D::pressure), 11.0316e6, 1e2);  // Table 6.2: 1600 psi (11.03 MPa)
  EXPECT_DOUBLE_EQ(si("95 mph", D::velocity), 95 * 1609.344 / 3600);
  EXPECT_NEAR(si("95 mph", D::velocity), 42.47, 0.01);
  EXPECT_DOUBLE_EQ(si("13.9 deg", D::angle), 13.9 * M_PI / 180);
  EXPECT_DOUBLE_EQ(si("10 lb", D::mass), 10 * kPound);
  // The source's density unit: 0.000114 lbf s^2 / in^4 = 1218.31 kg/m^3 (soil A, 1.218 Mg/m^3 in
  // Table 6.2; "1218.4" is that rounded up).
  const double lbf_s2_in4 = kLbf / std::pow(kInch, 4);
  EXPECT_NEAR(si("0.000114 lbf*s^2/in^4", D::density), 0.000114 * lbf_s2_in4, 1e-9);
  EXPECT_NEAR(si("0.000114 lbf*s^2/in^4", D::density), 1218.31, 0.01);
  EXPECT_DOUBLE_EQ(si("1.218 Mg/m^3", D::density), 1218.0);
  EXPECT_DOUBLE_EQ(si("0.7 1/s", D::rate), 0.7);
  EXPECT_DOUBLE_EQ(si("0.7 s^-1", D::rate), 0.7);
  EXPECT_DOUBLE_EQ(si("600 rpm", D::angular_velocity), 20 * M_PI);
  EXPECT_DOUBLE_EQ(si("100 lbf*ft", D::torque), 100 * kLbf * kFoot);
  EXPECT_DOUBLE_EQ(si("20 kg*m^2", D::moment_of_inertia), 20.0);
  EXPECT_DOUBLE_EQ(si("23in", D::length), 23 * kInch);  // no space
  EXPECT_DOUBLE_EQ(si("2.5", D::dimensionless), 2.5);
}

TEST(Units, MalformedExpressionsAreRefused) {
  EXPECT_THROW(parse_quantity("23 inch"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("in"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("23 m^x"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("23 m*"), std::invalid_argument);
}

TEST(Scenario, UnitsInTheFileAreConvertedAndEchoedInSI) {
  const Scenario s = parse_scenario(
      "[wheel]\nradius = \"23 in\"\nload = [\"0 lbf\", \"9300 lbf\"]\nspeed = \"95 mph\"\nangle = "
      "\"13.9 deg\"\n"
      "[soil]\nE2 = \"1600 psi\"\ndensity = \"0.000114 lbf*s^2/in^4\"\n",
      "units.toml");
  EXPECT_DOUBLE_EQ(s.wheels.front().wheel.radius, 23 * kInch);
  EXPECT_DOUBLE_EQ(s.wheels.front().wheel.load[1], 9300 * kLbf);
  EXPECT_NEAR(s.wheels.front().wheel.angle_deg, 13.9, 1e-12);
  EXPECT_NEAR(s.soil.density, 1218.31, 0.01);
  EXPECT_DOUBLE_EQ(s.inputs["wheel"]["radius"].get<double>(), 23 * kInch);
  EXPECT_DOUBLE_EQ(s.inputs["wheel"]["speed"].get<double>(), 95 * 0.44704);
  EXPECT_DOUBLE_EQ(s.inputs["wheel"]["angle"].get<double>(), 13.9 * M_PI / 180);  // rad in the echo
  EXPECT_DOUBLE_EQ(s.inputs["soil"]["E2"].get<double>(), 1600 * kPsi);
  // Plain numbers are SI, except the angle in degrees.
  const Scenario p = parse_scenario("[wheel]\nradius = 0.6\nangle = 10\n", "plain.toml");
  EXPECT_DOUBLE_EQ(p.wheels.front().wheel.radius, 0.6);
  EXPECT_DOUBLE_EQ(p.wheels.front().wheel.angle_deg, 10.0);
}

TEST(Scenario, EmptyFileIsTheReferenceLandingOnSoilA) {
  const Scenario s = parse_scenario("", "empty.toml");
  EXPECT_DOUBLE_EQ(s.wheels.front().wheel.radius, 0.5842);
  EXPECT_DOUBLE_EQ(s.soil.density, 1218.0);
  EXPECT_DOUBLE_EQ(s.soil_model.values.number("poisson"), 0.185);
  EXPECT_EQ(s.domain.nodes_x, 45);
  EXPECT_EQ(s.domain.nodes_y, 10);
  EXPECT_EQ(s.domain.refine, 1);
  // Touch-down 3 ft from the rear: node 11 of the 45 lines over 12 ft (model.md 8).
  EXPECT_FALSE(s.wheels.front().wheel.touchdown_node);
  EXPECT_EQ(s.wheels.front().wheel.touchdown_x.value_or(-1.0), 3 * 0.3048);
  EXPECT_EQ(s.inputs["wheel"]["touchdown_x"].get<double>(), 3 * 0.3048);
  // 10 lb = 4.5359237 kg exactly; 1e-12: round-off of the product.
  EXPECT_NEAR(s.inputs["wheel"]["inertia"].get<double>(), 0.5 * 4.5359237 * 0.5842 * 0.5842, 1e-12);
  EXPECT_EQ(s.output.directory, fs::path("out") / "empty");
}

// The message of the InputError that parsing `text` throws ("" when none is thrown).
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(text, "bad.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos)
      << "message: \"" << message << "\" lacks \"" << part << "\"";
}

TEST(ScenarioErrors, MalformedToml) {
  const std::string m = error_of("[wheel]\nradius = 0.5\n[soil\n");
  expect_contains(m, "bad.toml:3");
  expect_contains(m, "malformed TOML");
}

TEST(ScenarioErrors, WrongType) {
  const std::string m = error_of("[meta]\ntitle = \"t\"\n[wheel]\nradius = true\n");
  expect_contains(m, "bad.toml:4");
  expect_contains(m, "'wheel.radius'");
  expect_contains(m, "expected a length");
  expect_contains(m, "found true");
  const std::string n = error_of("[domain]\nnodes_x = 45.0\n");
  expect_contains(n, "bad.toml:2");
  expect_contains(n, "'domain.nodes_x'");
  expect_contains(n, "an integer");
  const std::string w = error_of("[soil]\nmodel = 3\n");
  expect_contains(w, "'soil.model'");
  expect_contains(w, "one of drucker-prager, elastic, modified-cam-clay, mohr-coulomb, sls, sls-mohr-coulomb");
}

TEST(ScenarioErrors, UnknownKeyWithDidYouMean) {
  const std::string m = error_of("[wheel]\nradius = 0.5\nwidht = 0.4\n");
  expect_contains(m, "bad.toml:3");
  expect_contains(m, "unknown key 'wheel.widht'");
  expect_contains(m, "did you mean 'width'");
  const std::string s = error_of("[wheell]\nradius = 0.5\n");
  expect_contains(s, "bad.toml:1");
  expect_contains(s, "unknown key 'wheell'");
  expect_contains(s, "did you mean 'wheel'");
  // [wheels] as a table, not the array of tables [[wheels]]: the message names both forms.
  const std::string t = error_of("[wheels]\nradius = 0.5\n");
  expect_contains(t, "bad.toml:1");
  expect_contains(t, "an array of tables, [[wheels]]");
  expect_contains(t, "a single wheel is the table [wheel]");
  // The list of sections names every one, [gear] too (read with wheel.motion = "gear").
  expect_contains(error_of("[gearr]\nx = 1\n"), "are: boundaries, contact, domain, gear, meta, output, soil, solver, wheel, wheels");
  const std::string w = error_of("[boundaries]\nbottom = \"fixd\"\n");
  expect_contains(w, "bad.toml:2");
  expect_contains(w, "did you mean \"fixed\"");
}

TEST(ScenarioErrors, ValueOutOfRange) {
  const std::string m = error_of("[soil]\npoisson = 0.5\n");
  expect_contains(m, "bad.toml:2");
  expect_contains(m, "'soil.poisson'");
  expect_contains(m, "(-1, 0.5)");
  expect_contains(m, "found 0.5");
  expect_contains(error_of("[soil]\nE2 = -1.0\n"), "'soil.E2'");
  expect_contains(error_of("[soil]\ndensity = 0\n"), "'soil.density'");
  expect_contains(error_of("[wheel]\ntouchdown_node = 45\n"), "'wheel.touchdown_node'");
  expect_contains(error_of("[wheel]\ntouchdown_x = 1.0\ntouchdown_node = 3\n"), "not both");
  // A probe outside the rectangle is bad input, not a failed run.
  const std::string p = error_of("[output]\nprobes = [[1.0, 0.1], [10.0, 0.1]]\n");
  expect_contains(p, "bad.toml:2");
  expect_contains(p, "'output.probes'");
  expect_contains(p, "probe 1");
}

TEST(ScenarioErrors, WrongUnitDimension) {
  const std::string m = error_of("[wheel]\nradius = \"23 kg\"\n");
  expect_contains(m, "bad.toml:2");
  expect_contains(m, "'wheel.radius'");
  expect_contains(m, "expected a length");
  expect_contains(m, "\"23 kg\", which is a mass");
  // A spelled-out or miscased unit is named with the symbol meant.
  expect_contains(error_of("[wheel]\nradius = \"23 inch\"\n"), "unknown unit \"inch\" in \"inch\" (did you mean \"in\"?)");
  expect_contains(error_of("[wheel]\nmass = \"80 pounds\"\n"), "(did you mean \"lb\" (mass) or \"lbf\" (force)?)");
  expect_contains(error_of("[soil]\nE2 = \"11 MPA\"\n"), "(did you mean \"MPa\"?)");
  expect_contains(error_of("[wheel]\nradius = \"23 furlong\"\n"), "unknown unit \"furlong\" in \"furlong\"");
}

TEST(ScenarioErrors, MissingFile) {
  const fs::path missing = fs::temp_directory_path() / "wheelsoil_no_such_scenario.toml";
  fs::remove(missing);
  try {
    load_scenario(missing);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_contains(e.what(), missing.string());
    expect_contains(e.what(), "cannot read");
  }
  EXPECT_THROW(load_scenario(fs::temp_directory_path()),
               InputError);  // a directory is not a scenario
}

TEST(ScenarioErrors, FileErrorsNameTheFile) {
  const fs::path file = fs::temp_directory_path() / "wheelsoil_test_scenario_bad.toml";
  std::ofstream(file) << "# comment\n[wheel]\nradius = \"23 kg\"\n";
  try {
    load_scenario(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_contains(e.what(), file.string() + ":3");
    expect_contains(e.what(), "'wheel.radius'");
  }
  fs::remove(file);
}

TEST(ScenarioOverrides, SetReplacesAndIsCheckedLikeTheFile) {
  const Scenario s =
      parse_scenario("[wheel]\nradius = \"23 in\"\n", "o.toml", {"wheel.radius=0.8"});
  EXPECT_DOUBLE_EQ(s.wheels.front().wheel.radius, 0.8);
  EXPECT_DOUBLE_EQ(s.inputs["wheel"]["radius"].get<double>(), 0.8);
  // A value with a unit, quoted as TOML or as a bare word.
  EXPECT_DOUBLE_EQ(parse_scenario("", "o.toml", {"wheel.radius=\"20 in\""}).wheels.front().wheel.radius,
                   20 * kInch);
  EXPECT_DOUBLE_EQ(parse_scenario("", "o.toml", {"wheel.radius=20 in"}).wheels.front().wheel.radius, 20 * kInch);
  EXPECT_DOUBLE_EQ(parse_scenario("", "o.toml", {"wheel.load=[0, \"9300 lbf\"]"}).wheels.front().wheel.load[1],
                   9300 * kLbf);
  EXPECT_FALSE(parse_scenario("", "o.toml", {"contact.centripetal=false"}).contact.centripetal);
  // Errors of a --set name it.
  const std::string m = error_of("", {"soil.poisson=0.5"});
  expect_contains(m, "--set soil.poisson");
  expect_contains(error_of("", {"wheel.radus=0.5"}), "did you mean 'radius'");
  expect_contains(error_of("", {"wheel.radius"}), "KEY=VALUE");
  expect_contains(error_of("", {"wheel..radius=1"}), "empty part");
}

TEST(ScenarioOverrides, BareWordIsAString) {
  const Scenario s =
      parse_scenario("", "o.toml", {"boundaries.bottom=fixed", "meta.title=Soil bin test"});
  EXPECT_EQ(s.boundaries[BoundarySide::bottom], BoundaryType::fixed);
  EXPECT_EQ(s.title, "Soil bin test");
  EXPECT_EQ(s.inputs["boundaries"]["bottom"], "fixed");
  // "isotropic": G = E2 / (2 (1 + nu)) instead of soil A's measured G.
  const Scenario iso = parse_scenario("", "o.toml", {"soil.shear_modulus=isotropic"});
  EXPECT_TRUE(iso.soil_model.values.is_word("shear_modulus", "isotropic"));
  EXPECT_EQ(iso.inputs["soil"]["shear_modulus"], "isotropic");
  const double e2 = iso.soil_model.values.number("E2"),
               nu = iso.soil_model.values.number("poisson");
  EXPECT_DOUBLE_EQ(make_constitutive_model(iso.soil_model)->shear_modulus(),
                   e2 / (2.0 * (1.0 + nu)));
}

TEST(ScenarioOverrides, DottedKeyIntoAMissingSection) {
  const Scenario s = parse_scenario("[wheel]\nradius = 0.6\n", "o.toml",
                                    {"boundaries.surface_load.pressure=\"50 kPa\"",
                                     "boundaries.surface_load.x_max=2.0", "wheel.enabled=false"});
  EXPECT_TRUE(s.boundaries.surface_load.enabled);
  EXPECT_DOUBLE_EQ(s.boundaries.surface_load.pressure, 50e3);
  EXPECT_DOUBLE_EQ(s.inputs["boundaries"]["surface_load"]["x_max"].get<double>(), 2.0);
  EXPECT_FALSE(s.wheels.front().wheel.enabled);
  EXPECT_DOUBLE_EQ(s.wheels.front().wheel.radius, 0.6);  // the file's other keys stay
  // A section that does not exist at all is still an unknown key.
  expect_contains(error_of("", {"wheal.radius=0.5"}), "did you mean 'wheel'");
  // A value cannot hold a key.
  expect_contains(error_of("[wheel]\nradius = 0.5\n", {"wheel.radius.x=1"}), "not a section");
}

// Via the binary: bad input exits 2 and writes nothing into the output directory.
using wheelsoil::testing::run_wheelsoil;

TEST(ScenarioEndToEnd, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = fs::temp_directory_path() / "wheelsoil_test_scenario_e2e";
  fs::remove_all(dir);
  const fs::path file = fs::temp_directory_path() / "wheelsoil_test_scenario_e2e.toml";
  const std::string out = " -o " + dir.string() + " --quiet";
  const std::pair<const char*, const char*> bad[] = {
      {"[wheel\n", ""},                              // malformed TOML
      {"[wheel]\nradius = true\n", ""},              // wrong type
      {"[wheel]\nradus = 0.5\n", ""},                // unknown key
      {"[soil]\npoisson = 0.5\n", ""},               // out of range
      {"[wheel]\nradius = \"23 kg\"\n", ""},         // wrong dimension
      {"", " --set solver.dt=1.0"},                  // above the stability limit (found when built)
      {"", " --set 'output.probes=[[10.0, 0.1]]'"},  // probe outside the domain
      {"", " --set wheel.touchdown_x=99.0"},         // off the surface
  };
  for (const auto& [text, extra] : bad) {
    std::ofstream(file) << text;
    EXPECT_EQ(run_wheelsoil("run " + file.string() + out + extra), 2) << text << extra;
    EXPECT_FALSE(fs::exists(dir)) << text << extra;
  }
  EXPECT_EQ(
      run_wheelsoil("run " + (fs::temp_directory_path() / "wheelsoil_no_such.toml").string() + out),
      2);
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(file);
}

}  // namespace
}  // namespace wheelsoil
