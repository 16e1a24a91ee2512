// Alternative keys (docs/scenario.md): wheel.touchdown_x and wheel.touchdown_node say the same
// thing two ways. A scenario gives one of them; a --set of one replaces the other from the file,
// and both with --set, or both in the file, are refused.
#include <gtest/gtest.h>

#include <string>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

namespace {

using namespace wheelsoil;

std::string error_of(const std::string& text, const std::vector<std::string>& sets) {
  try {
    parse_scenario(text, "alternatives.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AlternativeKeys, SetTouchdownXReplacesTheFilesTouchdownNode) {
  const Scenario s = parse_scenario("[wheel]\ntouchdown_node = 20\n", "alternatives.toml",
                                    {"wheel.touchdown_x=3 ft"});
  EXPECT_FALSE(s.wheels.front().wheel.touchdown_node);
  EXPECT_EQ(s.wheels.front().wheel.touchdown_x.value_or(-1.0), 3 * 0.3048);
  EXPECT_FALSE(s.inputs["wheel"].contains("touchdown_node"));
}

TEST(AlternativeKeys, SetTouchdownNodeReplacesTheFilesTouchdownX) {
  const Scenario s = parse_scenario("[wheel]\ntouchdown_x = \"3 ft\"\n", "alternatives.toml",
                                    {"wheel.touchdown_node=5"});
  EXPECT_EQ(s.wheels.front().wheel.touchdown_node.value_or(-1), 5);
  EXPECT_FALSE(s.wheels.front().wheel.touchdown_x);
  EXPECT_EQ(s.inputs["wheel"]["touchdown_node"].get<int>(), 5);
}

TEST(AlternativeKeys, BothWithSetAreRefused) {
  const std::string m = error_of("", {"wheel.touchdown_x=1.0", "wheel.touchdown_node=5"});
  EXPECT_NE(m.find("wheel.touchdown_node and wheel.touchdown_x are alternatives"),
            std::string::npos)
      << m;
}

TEST(AlternativeKeys, BothInTheFileAreRefused) {
  const std::string m = error_of("[wheel]\ntouchdown_x = 1.0\ntouchdown_node = 3\n", {});
  EXPECT_NE(m.find("key 'wheel.touchdown_x'"), std::string::npos) << m;
  EXPECT_NE(m.find("not both"), std::string::npos) << m;
}

TEST(AlternativeKeys, ApplyOverrideErasesOnlyTheAlternativeFromTheFile) {
  toml::table root = toml::parse("[wheel]\ntouchdown_node = 11\nradius = 0.6\n");
  apply_override(root, "wheel.touchdown_x=0.5");
  const toml::table& wheel = *root["wheel"].as_table();
  EXPECT_FALSE(wheel.contains("touchdown_node"));
  EXPECT_EQ(wheel["touchdown_x"].value_or(0.0), 0.5);
  EXPECT_EQ(wheel["radius"].value_or(0.0), 0.6);
}

}  // namespace
