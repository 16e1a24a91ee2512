// A numeric command-line option with a bad value is refused with exit status 2 (model.md 12) and
// one line that names the option and says what was expected and what was found; no multi-line
// dump of the option's range (CLI11 printed the largest double) and no second line.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "program_output.hpp"

namespace {

using wheelsoil::testing::run_wheelsoil_output;

struct BadOption {
  std::string arguments;  // after the program name
  std::string option;     // the option the message must name
  std::string found;      // the value the message must quote
};

TEST(OptionErrors, EachBadNumericOptionIsOneReadableLine) {
  const BadOption cases[] = {
      {"run --threads 0", "--threads", "found 0"},
      {"run --threads two", "--threads", "found two"},
      {"run --threads 1.5", "--threads", "found 1.5"},
      {"plot out/none --exaggeration 0", "--exaggeration", "found 0"},
      {"plot out/none --exaggeration -3", "--exaggeration", "found -3"},
      {"run --checkpoint-every -1 -o out/none", "--checkpoint-every", "-1"},
      {"run --checkpoint-every '-5 ms' -o out/none", "--checkpoint-every", "-5 ms"},
      {"sweep " + std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml --jobs 0",
       "--jobs", "found 0"},
  };
  for (const BadOption& c : cases) {
    const auto r = run_wheelsoil_output(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.arguments << "\n"
                                                                     << r.output;
    EXPECT_NE(r.output.find(c.option), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("expected a positive"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.found), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("179769"), std::string::npos) << r.output;
  }
}

TEST(OptionErrors, GoodValuesPassTheChecks) {
  // Valid values get past the option checks: the commands then fail for their own reason (no run
  // to continue or to plot), and the message is about that, not about the option.
  for (const std::string arguments : {"run --threads 2 --restart out/none-such-run",
                                      "plot out/none-such-run --exaggeration 0.5"}) {
    const auto r = run_wheelsoil_output(arguments);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(r.output.find("--threads"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("--exaggeration"), std::string::npos) << r.output;
  }
}

}  // namespace
