// The built-in defaults are the reference landing of model.md 8 exactly as the shipped
// scenarios/thesis/landing-soil-a.toml writes it: an empty scenario and that file give the same `inputs`
// (every value in SI, as `wheelsoil info` prints them), value for value and bit for bit, apart from
// the title and the keys whose default differs from the file on purpose: the hour-glass control
// (solver.hourglass* and solver.kinematics: the file names the thesis's methods, the defaults are
// others that converge under refinement), the firm base (boundaries.firm_base_depth: the file
// names the source's pure dashpot, the default is a stratum 3 m down) and the touch-down point (wheel.touchdown_node / touchdown_x: the default is a position).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, nlohmann::json>& out) {
  for (const auto& [key, value] : j.items()) {
    if (value.is_object())
      flatten(value, prefix + key + ".", out);
    else
      out[prefix + key] = value;
  }
}

bool differs_on_purpose(const std::string& key) {
  return key == "meta.title" || key.rfind("solver.hourglass", 0) == 0 || key == "solver.kinematics" ||
         key == "wheel.touchdown_node" || key == "wheel.touchdown_x" || key == "boundaries.firm_base_depth";
}

TEST(ReferenceDefaults, EmptyScenarioEqualsTheShippedReferenceFile) {
  // An empty file of the same name, so that output.directory (out/<file stem>) is the same too.
  const fs::path dir =
      fs::temp_directory_path() / ("reference_defaults_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "landing-soil-a.toml") << "";
  std::map<std::string, nlohmann::json> defaults, file;
  flatten(load_scenario(dir / "landing-soil-a.toml").inputs, "", defaults);
  flatten(load_scenario(fs::path(WHEELSOIL_SOURCE_DIR) / "scenarios/thesis/landing-soil-a.toml").inputs,
          "", file);
  fs::remove_all(dir);
  ASSERT_GT(defaults.size(), 40u);  // the whole echo, not a part of it
  for (const auto& [key, value] : file) {
    if (differs_on_purpose(key)) continue;
    ASSERT_TRUE(defaults.count(key)) << key << " is in the file's inputs only";
    // Exact: the defaults are the file's values as the unit parser converts them.
    EXPECT_EQ(defaults[key], value)
        << key << ": default " << defaults[key].dump() << ", file " << value.dump();
  }
  for (const auto& [key, value] : defaults)
    EXPECT_TRUE(differs_on_purpose(key) || file.count(key))
        << key << " is in the defaults' inputs only";
}

}  // namespace
}  // namespace wheelsoil
