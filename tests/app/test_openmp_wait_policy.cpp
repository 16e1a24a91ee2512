// The program's OpenMP threads wait passively (they sleep at once at the end of a parallel loop)
// unless the user chose a wait policy: two runs side by side on the same cores then do not spin
// away each other's time. Observed through the runtime's own report of its settings
// (OMP_DISPLAY_ENV=verbose, printed by the GNU runtime when the program is loaded): the program
// that computes has GOMP_SPINCOUNT 0, the passive policy; a policy the user set is kept.
#include <gtest/gtest.h>

#include <string>

#include "program_output.hpp"

namespace {

using wheelsoil::testing::run_wheelsoil_output;

// The value the last report of the runtime gives to `name` ("" when there is none).
std::string last_reported(const std::string& output, const std::string& name) {
  const std::string key = "  " + name + " = '";
  const std::size_t at = output.rfind(key);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + key.size();
  return output.substr(begin, output.find('\'', begin) - begin);
}

TEST(OpenMPWaitPolicy, ThreadsWaitPassivelyByDefault) {
  const auto r = run_wheelsoil_output(
      "--version", "-u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_NE(r.output.find("wheelsoil "), std::string::npos) << r.output;
  EXPECT_EQ(last_reported(r.output, "OMP_WAIT_POLICY"), "PASSIVE") << r.output;
  EXPECT_EQ(last_reported(r.output, "GOMP_SPINCOUNT"), "0") << r.output;
}

TEST(OpenMPWaitPolicy, ThePolicyTheUserSetIsKept) {
  const auto active = run_wheelsoil_output(
      "--version", "-u GOMP_SPINCOUNT OMP_WAIT_POLICY=ACTIVE OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(active.status, 0) << active.output;
  EXPECT_EQ(last_reported(active.output, "OMP_WAIT_POLICY"), "ACTIVE") << active.output;
  const auto spin = run_wheelsoil_output(
      "--version", "-u OMP_WAIT_POLICY GOMP_SPINCOUNT=1000 OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(spin.status, 0) << spin.output;
  EXPECT_EQ(last_reported(spin.output, "GOMP_SPINCOUNT"), "1000") << spin.output;
}

}  // namespace
