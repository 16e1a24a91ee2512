// A run that would take no step is refused before anything is written (model.md 11): exit
// status 2, a message that gives the reason, and no run directory. Checked through the program
// for a wheel whose lowest point starts on the last surface node (its contact patch is then at
// the front end) or on the first (at the rear end), and for an end time or max_steps of 0 (the
// scenario's ranges refuse those).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_program.hpp"

namespace {

namespace fs = std::filesystem;

// Runs WHEELSOIL_BINARY with `arguments`; its exit status, and its standard error in `printed`.
int run_capturing(const std::string& arguments, std::string& printed) {
  const fs::path log =
      fs::temp_directory_path() / ("wheelsoil_no_step_log_" + std::to_string(getpid()));
  const std::string command =
      std::string(WHEELSOIL_BINARY) + " " + arguments + " > /dev/null 2> '" + log.string() + "'";
  const int status = std::system(command.c_str());
  printed = wheelsoil::testing::read_file(log);
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Refusal {
  const char* set;     // the --set that makes the run take no step
  const char* reason;  // what the message must say
};

TEST(NoStepRun, IsRefusedWithItsReasonAndWritesNothing) {
  const fs::path dir =
      fs::temp_directory_path() / ("wheelsoil_no_step_" + std::to_string(getpid()));
  fs::remove_all(dir);
  // The reference grid has 45 vertical lines: surface nodes 0 .. 44.
  const Refusal refusals[] = {
      {"wheel.touchdown_node=44",
       "the run would take no step: the wheel's contact patch reached the front end"},
      {"wheel.touchdown_node=0",
       "the run would take no step: the wheel's contact patch reached the rear end"},
      {"solver.end_time=0", "solver.end_time"},
      {"solver.max_steps=0", "solver.max_steps"},
  };
  for (const Refusal& r : refusals) {
    std::string printed;
    EXPECT_EQ(run_capturing("run -q -o " + dir.string() + " --set " + r.set, printed), 2) << r.set;
    EXPECT_NE(printed.find(r.reason), std::string::npos) << r.set << ": " << printed;
    EXPECT_FALSE(fs::exists(dir)) << r.set;
  }
}

}  // namespace
