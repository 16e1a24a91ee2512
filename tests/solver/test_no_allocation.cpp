// No heap allocation inside the time loop: the global operator new of the test program
// counts its calls, and a landing (soil, wheel in contact, hour-glass control, transmitting
// boundaries) is stepped with the counter watched. Every buffer of the solver and of the contact
// is sized before the first step. The counter also adds up the bytes asked for: a raw field
// snapshot streams the soil's arrays through a fixed room (output/raw_vtu_stream.hpp) and
// allocates a small part of its file, not a copy of its arrays.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "output/field_snapshots.hpp"
#include "run/simulation.hpp"

// The replacements pair malloc with free throughout; GCC 12 sees an inlined std::allocator call
// that ends in the replaced operator delete and takes it for a mismatch.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long long> g_allocations{0};
std::atomic<long long> g_allocated_bytes{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  g_allocated_bytes += (long long)size;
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

// An ALE soil remapped at every step: the mesh motion and the remap's scratch are sized at the
// first remap (during the touch-down steps), and nothing is allocated after it.
TEST(NoAllocation, AnAleLandingRemapsWithoutHeapAllocation) {
  Simulation sim(load_scenario(std::nullopt, {"output.vtk=false", "solver.mesh_motion=\"ale\"", "solver.ale.every=1"}));
  for (int s = 0; s < 20; ++s) sim.step();
  ASSERT_GT(sim.contact()->observables().n_contact, 0);
  ASSERT_GT(sim.ale_record()->remaps, 10u);
  const long long before = g_allocations.load();
  for (int s = 0; s < 100; ++s) sim.step();
  EXPECT_EQ(g_allocations.load() - before, 0) << "heap allocations in 100 steps with remaps";
}

// A landing on a window that follows the wheel (model.md 2.11), its lead so long that the window
// shifts as the wheel travels a column: the shifts move every array in place, the entering
// column comes from the column mesher's scratch and the departed surface nodes' record was
// reserved for the whole runway.
void expect_no_allocation_while_shifting(std::vector<std::string> overrides) {
  for (const char* o : {"output.vtk=false", "domain.follow_wheel=true", "domain.runway_length=20.0",
                        "domain.window_lead=2.8"})
    overrides.push_back(o);
  Simulation sim(load_scenario(std::nullopt, overrides));
  for (int s = 0; s < 20; ++s) sim.step();
  ASSERT_GT(sim.contact()->observables().n_contact, 0);
  const long long shifts = sim.window()->shifts();
  const long long before = g_allocations.load();
  for (int s = 0; s < 100; ++s) sim.step();
  EXPECT_EQ(g_allocations.load() - before, 0) << "heap allocations in 100 steps with shifts";
  EXPECT_GT(sim.window()->shifts(), shifts + 5);
}

TEST(NoAllocation, AWindowThatFollowsTheWheelShiftsWithoutHeapAllocation) { expect_no_allocation_while_shifting({}); }

// The same with an ALE soil remapped at every step: its mesh motion shifts with the window.
TEST(NoAllocation, AnAleWindowShiftsAndRemapsWithoutHeapAllocation) {
  expect_no_allocation_while_shifting({"solver.mesh_motion=\"ale\"", "solver.ale.every=1"});
}

// A 360 x 80 landing's raw snapshot is 8.2 MB. Its writer's room is 384 KiB (256 KiB of values,
// 128 of bytes) whatever the mesh, and a snapshot's XML and sources a few kilobytes: the writer and
// its first two snapshots allocate less than 1/8 of a file (the room 2.7 times over), and a later
// snapshot less than 1 % of it. A writer that copied its arrays whole, as before, allocated
// more than a file at its first snapshot.
TEST(NoAllocation, ARawSnapshotAllocatesASmallPartOfItsFile) {
  const Simulation sim(load_scenario(
      std::nullopt, {"output.vtk=false", "domain.packing_y=0", "domain.nodes_x=361", "domain.nodes_y=81"}));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wheelsoil_raw_snapshot_allocation";
  std::filesystem::remove_all(dir);
  const long long start = g_allocated_bytes.load();
  FieldSnapshotWriter writer(dir, VtuEncoding::raw);
  writer.write(0.0, sim.soil(), sim.contacts());
  writer.write(1e-4, sim.soil(), sim.contacts());
  const long long two = g_allocated_bytes.load() - start;
  writer.write(2e-4, sim.soil(), sim.contacts());
  const long long third = g_allocated_bytes.load() - start - two;
  const auto file = (long long)std::filesystem::file_size(dir / "fields" / "field_0002.vtu");
  EXPECT_GT(file, 8'000'000);
  EXPECT_LT(two, file / 8) << "bytes allocated by the writer and its first two snapshots";
  EXPECT_LT(third, file / 100) << "bytes allocated by the third snapshot";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
