// Regression tests of the scenario reader and the unit parser found with the fuzz target
// (fuzz/fuzz_scenario.cpp, scripts/fuzz.sh): each input here once crashed or had undefined
// behaviour; now it must be rejected with the documented errors (InputError for scenario text,
// std::invalid_argument for a quantity). The seed corpus runs through the same checks, so the
// corpus inputs stay accepted or cleanly rejected in the ordinary (GCC) test build too.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "parameters/units.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

// What the fuzz target does with one input; false (with the message) for any other exception.
::testing::AssertionResult handled(const std::string& text) {
  try {
    try {
      (void)parse_scenario(text, "fuzz.toml");
    } catch (const InputError&) {
    } catch (const std::invalid_argument&) {
    } catch (const CheckpointError&) {
    }
    try {
      (void)parse_quantity(text);
    } catch (const InputError&) {
    } catch (const std::invalid_argument&) {
    } catch (const CheckpointError&) {
    }
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "undocumented exception: " << e.what();
  }
  return ::testing::AssertionSuccess();
}

TEST(FuzzRegressions, SeedCorpusIsHandled) {
  const fs::path corpus = fs::path(WHEELSOIL_SOURCE_DIR) / "fuzz/corpus/scenario";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_TRUE(handled(s.str())) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 10);
}

// units.cpp: sign * power overflowed int for a power of -2147483648 after '/' (UBSan: signed
// integer overflow), and the exponents of a product overflowed for large powers.
TEST(FuzzRegressions, HugeUnitPowersAreRejected) {
  for (const char* text : {"1 s/m^-2147483648", "1 m^-2147483648", "1 m^2147483647", "1 m^2000000000*m^2000000000",
                           "1 m^13", "1 m^12*m^12*m^12*m^12*m^12*m^12*m^12*m^12*m^12"}) {
    EXPECT_THROW(parse_quantity(text), std::invalid_argument) << text;
    EXPECT_TRUE(handled(text)) << text;
  }
  EXPECT_THROW(parse_scenario("[wheel]\nradius = \"1 m^2000000000*m^2000000000\"\n", "fuzz.toml"), InputError);
  // Ordinary powers still work.
  EXPECT_DOUBLE_EQ(parse_quantity("2 m^3").value_si, 2.0);
  EXPECT_EQ(parse_quantity("1 kg*m^2/s^2").dimension, dimensions::torque);
  EXPECT_EQ(parse_quantity("1 m^12/m^12").dimension, dimensions::dimensionless);
}

// A quantity whose value is not finite ("inf m", "nan psi", or a product beyond the double
// range) is no value at all.
TEST(FuzzRegressions, NonFiniteQuantitiesAreRejected) {
  for (const char* text : {"inf m", "-inf s", "nan psi", "infinity", "NaN", "1e308 psi", "1e300 in^-12"}) {
    EXPECT_THROW(parse_quantity(text), std::invalid_argument) << text;
    EXPECT_TRUE(handled(text)) << text;
  }
  EXPECT_THROW(parse_scenario("[wheel]\nradius = \"inf in\"\n", "fuzz.toml"), InputError);
  EXPECT_THROW(parse_scenario("[wheel]\nradius = nan\n", "fuzz.toml"), InputError);
  EXPECT_THROW(parse_scenario("[wheel]\nradius = inf\n", "fuzz.toml"), InputError);
}

}  // namespace
}  // namespace wheelsoil
