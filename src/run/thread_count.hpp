#pragma once
// The thread count of a run that names none (`--threads` unset): all cores on a mesh that the
// soil's step runs in parallel (SoilModel::kParallelThreshold elements and more), one thread
// below it, where extra threads only wait in the few parallel regions left. Measured on whole
// runs, 1 thread against all, at domain.refine = 1 to 8 (scripts/thread_rule_study.sh,
// docs/performance.md "Threads by size").
#include <omp.h>

#include <cstddef>

#include "solver/soil_model.hpp"

namespace wheelsoil {

// The threads the process may use (OMP_NUM_THREADS, else the cores), read at start-up, before any
// run sets its own count.
inline const int kAvailableThreads = omp_get_max_threads();

inline int default_thread_count(std::size_t elements, int available) {
  return elements >= SoilModel::kParallelThreshold && available > 1 ? available : 1;
}

}  // namespace wheelsoil
