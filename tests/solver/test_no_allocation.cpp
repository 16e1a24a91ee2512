// No heap allocation inside the time loop: the global operator new of the test program
// counts its calls, and a landing (soil, wheel in contact, hour-glass control, transmitting
// boundaries) is stepped with the counter watched. Every buffer of the solver and of the contact
// is sized before the first step.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "run/simulation.hpp"

namespace {
std::atomic<long long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace wheelsoil {
namespace {

void expect_no_allocation_while_stepping(const std::vector<std::string>& overrides) {
  Simulation sim(load_scenario(std::nullopt, overrides));
  for (int s = 0; s < 20; ++s) sim.integrator().step(sim.system());  // touch-down
  ASSERT_GT(sim.contact()->observables().n_contact, 0);
  const long long before = g_allocations.load();
  ASSERT_GT(before, 0);  // the counter sees the allocations of the set-up
  for (int s = 0; s < 100; ++s) sim.integrator().step(sim.system());
  EXPECT_EQ(g_allocations.load() - before, 0) << "heap allocations in 100 steps";
}

TEST(NoAllocation, CentralDifferenceLandingStepsWithoutHeapAllocation) {
  expect_no_allocation_while_stepping({"output.vtk=false"});
}

TEST(NoAllocation, PredictorCorrectorUpdatedLagrangianStepsWithoutHeapAllocation) {
  expect_no_allocation_while_stepping({"solver.integrator=\"predictor-corrector\"", "solver.kinematics=\"updated-lagrangian\""});
}

}  // namespace
}  // namespace wheelsoil
