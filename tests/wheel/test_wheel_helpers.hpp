#pragma once
// Shared by the wheel tests (tests/wheel/test_wheel_*.cpp): the reference landing with `--set`
// style overrides, built and stepped through the program's own Simulation API so that a test
// can look at every step.
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil::testing {

// The reference landing (docs/model.md 8) with `--set` style overrides.
inline Scenario wheel_scenario(const std::vector<std::string>& overrides) {
  return parse_scenario("", "wheel_test.toml", overrides);
}

}  // namespace wheelsoil::testing
