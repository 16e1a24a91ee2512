// The environment the program computes in (app/runtime_environment.hpp):
//  - its OpenMP threads wait passively (they sleep at once at the end of a parallel loop) unless
//    the user chose a wait policy: two runs side by side on the same cores then do not spin away
//    each other's time. Observed through the runtime's own report of its settings
//    (OMP_DISPLAY_ENV=verbose, printed by the GNU runtime when the program is loaded): the
//    program that computes has GOMP_SPINCOUNT 0, the passive policy; a policy the user set is
//    kept.
//  - glibc's allocator advises huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) unless the user
//    set GLIBC_TUNABLES. Observed in the environment of a program that wheelsoil starts: `plot`
//    runs the plot script of WHEELSOIL_SCRIPTS, here one that writes out its environment.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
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

TEST(RuntimeEnvironment, OpenMPThreadsWaitPassivelyByDefault) {
  const auto r = run_wheelsoil_output(
      "--version", "-u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_NE(r.output.find("wheelsoil "), std::string::npos) << r.output;
  EXPECT_EQ(last_reported(r.output, "OMP_WAIT_POLICY"), "PASSIVE") << r.output;
  EXPECT_EQ(last_reported(r.output, "GOMP_SPINCOUNT"), "0") << r.output;
}

TEST(RuntimeEnvironment, TheOpenMPPolicyTheUserSetIsKept) {
  const auto active = run_wheelsoil_output(
      "--version", "-u GOMP_SPINCOUNT OMP_WAIT_POLICY=ACTIVE OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(active.status, 0) << active.output;
  EXPECT_EQ(last_reported(active.output, "OMP_WAIT_POLICY"), "ACTIVE") << active.output;
  const auto spin = run_wheelsoil_output(
      "--version", "-u OMP_WAIT_POLICY GOMP_SPINCOUNT=1000 OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(spin.status, 0) << spin.output;
  EXPECT_EQ(last_reported(spin.output, "GOMP_SPINCOUNT"), "1000") << spin.output;
}

// The GLIBC_TUNABLES (or "unset") that `plot` gives its script, run in `environment`; in a
// directory of its own, named after the test (CTest runs the tests side by side).
std::string tunables_of_the_plot_script(const std::string& environment) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() /
      ("wheelsoil_test_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir / "scripts");
  std::ofstream(dir / "scripts" / "plot_run.py")
      << "import os, sys\n"
         "open(os.path.join(sys.argv[1], 'tunables.txt'), 'w').write("
         "os.environ.get('GLIBC_TUNABLES', 'unset'))\n";
  const auto r = run_wheelsoil_output(
      "plot " + dir.string(), environment + " WHEELSOIL_SCRIPTS=" + (dir / "scripts").string());
  EXPECT_EQ(r.status, 0) << r.output;
  std::ostringstream tunables;
  tunables << std::ifstream(dir / "tunables.txt").rdbuf();
  fs::remove_all(dir);
  return tunables.str();
}

TEST(RuntimeEnvironment, TheAllocatorAdvisesHugePagesByDefault) {
  EXPECT_EQ(tunables_of_the_plot_script("-u GLIBC_TUNABLES"), "glibc.malloc.hugetlb=1");
  // With only the wait policy missing, the program is executed again too; the tunables stay.
  EXPECT_EQ(tunables_of_the_plot_script("-u OMP_WAIT_POLICY GLIBC_TUNABLES=glibc.malloc.hugetlb=1"),
            "glibc.malloc.hugetlb=1");
}

TEST(RuntimeEnvironment, TheTunablesTheUserSetAreKept) {
  EXPECT_EQ(
      tunables_of_the_plot_script("-u OMP_WAIT_POLICY GLIBC_TUNABLES=glibc.malloc.arena_max=2"),
      "glibc.malloc.arena_max=2");
}

}  // namespace
