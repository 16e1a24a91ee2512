// Messages about a scenario value of the wrong kind say what was written and what is needed:
// a float for an integer key reads as the float it is (45.0, not 45) with the integer to write;
// the example unit shown for a quantity key has that key's dimension (an angle key shows an angle).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "scenario/table_reader.hpp"
#include "parameters/units.hpp"

namespace wheelsoil {
namespace {

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    parse_scenario("", "empty.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ValueMessages, FloatForAnIntegerKeySaysItIsAFloat) {
  const std::string m = error_of({"domain.nodes_x=45.0"});
  EXPECT_NE(m.find("--set domain.nodes_x"), std::string::npos) << m;
  EXPECT_NE(m.find("expected an integer"), std::string::npos) << m;
  EXPECT_NE(m.find("found 45.0 (a floating-point number"), std::string::npos) << m;
  EXPECT_NE(m.find("without a decimal point: 45"), std::string::npos) << m;
  // A float that is no whole number gets no integer to write.
  const std::string half = error_of({"domain.nodes_y=9.5"});
  EXPECT_NE(half.find("found 9.5 (a floating-point number)"), std::string::npos) << half;
}

TEST(ValueMessages, AngleKeyShowsAnAngleExample) {
  for (const std::string value : {"true", "'5 m'"}) {
    const std::string m = error_of({"wheel.angle=" + value});
    EXPECT_NE(m.find("expected an angle"), std::string::npos) << m;
    EXPECT_NE(m.find("such as \"13.9 deg\""), std::string::npos) << m;
    EXPECT_EQ(m.find("23 in"), std::string::npos) << m;
  }
  const std::string length = error_of({"wheel.radius=true"});
  EXPECT_NE(length.find("such as \"23 in\""), std::string::npos) << length;
}

TEST(ValueMessages, EveryExampleHasItsDimension) {
  namespace D = dimensions;
  for (const Dimension d :
       {D::length, D::mass, D::time, D::rate, D::velocity, D::acceleration, D::force, D::pressure,
        D::density, D::moment_of_inertia, D::torque, D::angle, D::angular_velocity}) {
    const std::string example = unit_example(d);
    EXPECT_TRUE(parse_quantity(example).dimension == d)
        << example << " is not " << dimension_name(d);
  }
}

}  // namespace
}  // namespace wheelsoil
