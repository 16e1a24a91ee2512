#include "app/openmp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace wheelsoil::app {

void prefer_passive_openmp_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 0) != 0) return;
  execv("/proc/self/exe", argv);
  // Not executed again (no /proc): the runtime spins as it does by default; the variable stays
  // set for the programs this one starts (sweep variants, which then wait passively).
}

}  // namespace wheelsoil::app
