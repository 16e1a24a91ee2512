// The cost of hour-glass control on the reference landing (model.md 2.7, docs/reference-landing.md):
// results.hourglass_energy_ratio = energy_hourglass at the end / the largest strain_energy of the
// history, and the 10 % rule of explicit FE practice.
//  - The default control (Flanagan-Belytschko stiffness, s = 0.1) meets the rule on the reference
//    landing, on the source's grid and refined (domain.refine = 2). Measured 0.027 and 0.012;
//    the ratio falls with the mesh size (the hour-glass content of a smooth field falls like h^2).
//  - The source's Last-Harkness correction does not: measured 1.3 on the source's grid. A run
//    with it is warned about on stderr, in run.warnings of summary.json and in the report.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "output/summary.hpp"
#include "program_output.hpp"
#include "run/simulation.hpp"
#include "scenario/scenario.hpp"
#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

double landing_ratio(int refine) {
  Simulation sim(parse_scenario("", "landing.toml", {"domain.refine=" + std::to_string(refine)}));
  double largest = 0.0;
  while (!sim.stop_reason()) {
    sim.step();
    largest = std::max(largest, sim.history_record().value("strain_energy"));
  }
  const double ratio = hourglass_energy_ratio(sim.history_record(), largest);
  std::printf("  default control, refine %d: hour-glass energy %.1f J/m, largest strain energy %.1f J/m, ratio %.4f\n",
              refine, sim.history_record().value("energy_hourglass"), largest, ratio);
  EXPECT_GT(largest, 1000.0);  // the landing strains the soil (about 2 kJ/m)
  return ratio;
}

TEST(HourglassEnergy, DefaultControlMeetsTheTenPercentRuleOnTheReferenceLanding) {
  const double coarse = landing_ratio(1), fine = landing_ratio(2);
  EXPECT_LT(coarse, kHourglassEnergyLimit);
  EXPECT_LT(fine, kHourglassEnergyLimit);
  EXPECT_LT(fine, coarse);
}

struct ProgramRun {
  testing::ProgramResult result;
  nlohmann::json summary;
  std::string report;  // report.html ("" without figures)
};

ProgramRun run_landing(const std::string& name, const std::string& arguments, bool figures = false) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_hourglass_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ProgramRun r;
  r.result = testing::run_wheelsoil_output("run " + arguments + " -o " + dir.string() +
                                           (figures ? "" : " --set output.figures=false"));
  r.summary = nlohmann::json::parse(testing::read_file(dir / "summary.json"), nullptr, false);
  r.report = testing::read_file(dir / "report.html");
  fs::remove_all(dir);
  return r;
}

TEST(HourglassEnergy, TheSourcesControlOnTheReferenceLandingIsWarnedAbout) {
  const ProgramRun r = run_landing("lh", std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml", true);
  EXPECT_EQ(r.result.status, 0) << r.result.output;
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary["inputs"]["solver"]["hourglass"], "last-harkness");
  const double ratio = r.summary["results"]["hourglass_energy_ratio"].get<double>();
  EXPECT_GT(ratio, 1.0);  // measured 1.31
  EXPECT_NE(r.result.output.find("wheelsoil: warning: hour-glass energy is"), std::string::npos) << r.result.output;
  // Two warnings: the hour-glass energy, and the source's bottom of pure dashpots, which sinks
  // under the wheel (model.md 4.5).
  ASSERT_EQ(r.summary["run"]["warnings"].size(), 2u);
  EXPECT_NE(r.summary["run"]["warnings"][0].get<std::string>().find("bottom is still sinking"), std::string::npos);
  EXPECT_NE(r.summary["run"]["warnings"][1].get<std::string>().find("last-harkness"), std::string::npos);
  EXPECT_NE(r.report.find("<h2>Warnings</h2>"), std::string::npos);  // and the report says it
  EXPECT_NE(r.report.find("hour-glass energy is"), std::string::npos);
}

TEST(HourglassEnergy, TheDefaultControlGetsNoWarning) {
  const ProgramRun r = run_landing("fb", "");
  EXPECT_EQ(r.result.status, 0) << r.result.output;
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary["inputs"]["solver"]["hourglass"], "flanagan-belytschko");
  EXPECT_LT(r.summary["results"]["hourglass_energy_ratio"].get<double>(), kHourglassEnergyLimit);
  EXPECT_EQ(r.result.output.find("warning"), std::string::npos) << r.result.output;
  EXPECT_TRUE(r.summary["run"]["warnings"].empty());
}

TEST(HourglassEnergy, RatioOfARunWithoutStrainEnergy) {
  HistoryRecord row;
  row.add("energy_hourglass", 0.0, ColumnRole::dissipated);
  EXPECT_EQ(hourglass_energy_ratio(row, 0.0), 0.0);
  row.set("energy_hourglass", 1.0);
  EXPECT_FALSE(std::isfinite(hourglass_energy_ratio(row, 0.0)));
  EXPECT_EQ(hourglass_energy_ratio(row, 4.0), 0.25);
  EXPECT_EQ(hourglass_warning(0.10, nlohmann::json::object()), "");  // at the limit: no warning
  EXPECT_NE(hourglass_warning(0.11, nlohmann::json::object()), "");
}

}  // namespace
}  // namespace wheelsoil
