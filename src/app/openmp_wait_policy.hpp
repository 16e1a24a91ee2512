#pragma once
// How the OpenMP threads of a run wait at the end of each parallel loop. By default the GNU
// runtime spins for a while before it sleeps; two runs side by side on the same cores then burn
// their time slices spinning while the other run's threads wait for the core, and each runs many
// times slower than alone. Passive waiting (OMP_WAIT_POLICY=PASSIVE) sleeps at once.
namespace wheelsoil::app {

// Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set, sets OMP_WAIT_POLICY=PASSIVE and executes the
// program again with the same arguments: the runtime reads its environment when the program is
// loaded, before main, so setting it here alone would be too late. Returns when nothing is to be
// done or the program cannot be executed again (then the runtime's default policy stays).
void prefer_passive_openmp_wait(char** argv);

}  // namespace wheelsoil::app
