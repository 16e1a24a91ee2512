// summary.json records the run directory the outputs were written to (model.md 12,
// `run.directory`): an absolute path, also when -o gives a relative one, naming the directory that
// holds that summary.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "program_output.hpp"
#include "test_program.hpp"

namespace {

namespace fs = std::filesystem;

TEST(SummaryDirectory, RunDirectoryIsTheAbsolutePathUsed) {
  // Relative to the working directory of the test (ctest runs it in the build tree).
  const fs::path relative = "summary_directory_" + std::to_string(getpid());
  fs::remove_all(relative);
  const auto r = wheelsoil::testing::run_wheelsoil_output(
      "run --quiet --threads 1 --set solver.end_time=0.002 --set output.figures=false --set "
      "output.vtk=false -o ./" +
      relative.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json summary =
      nlohmann::json::parse(wheelsoil::testing::read_file(relative / "summary.json"));
  ASSERT_TRUE(summary["run"].contains("directory"));
  const fs::path recorded = summary["run"]["directory"].get<std::string>();
  EXPECT_TRUE(recorded.is_absolute()) << recorded;
  EXPECT_EQ(recorded, fs::absolute(relative).lexically_normal());
  EXPECT_TRUE(fs::equivalent(recorded, relative));
  fs::remove_all(relative);
}

}  // namespace
