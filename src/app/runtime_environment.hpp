#pragma once
// The environment that the runtime libraries read when the program is loaded, before main:
//  - OpenMP's wait policy. By default the GNU runtime spins for a while before it sleeps; two
//    runs side by side on the same cores then burn their time slices spinning while the other
//    run's threads wait for the core, and each runs many times slower than alone. Passive
//    waiting (OMP_WAIT_POLICY=PASSIVE) sleeps at once.
//  - glibc's allocator on transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1: it
//    advises the kernel to back the heap with 2 MiB pages where it can). The fields of a run and
//    of its snapshots are megabytes that the program touches for the first time at its start
//    and at its first snapshot; on 4 KiB pages that is one page fault per 4 KiB, which a virtual
//    machine makes slow (docs/performance.md, "Whole runs"). Where the kernel has no huge pages
//    for the program, the advice does nothing.
namespace wheelsoil::app {

// Sets OMP_WAIT_POLICY=PASSIVE unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set, and
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 unless GLIBC_TUNABLES is set; if it set either, executes
// the program again with the same arguments (setting them here alone would be too late). Returns
// when nothing is to be done or the program cannot be executed again (then the libraries'
// defaults stay).
void prefer_runtime_environment(char** argv);

}  // namespace wheelsoil::app
