#include "app/runtime_environment.hpp"

#include <unistd.h>

#include <cstdlib>

namespace wheelsoil::app {

void prefer_runtime_environment(char** argv) {
  bool changed = false;
  if (!std::getenv("OMP_WAIT_POLICY") && !std::getenv("GOMP_SPINCOUNT"))
    changed |= setenv("OMP_WAIT_POLICY", "PASSIVE", 0) == 0;
  if (!std::getenv("GLIBC_TUNABLES"))
    changed |= setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) == 0;
  if (!changed) return;
  execv("/proc/self/exe", argv);
  // Not executed again (no /proc): the libraries keep their defaults; the variables stay set for
  // the programs this one starts (sweep variants, which then have them from their start).
}

}  // namespace wheelsoil::app
