// MachineLoad (solver/machine_load.hpp): with more threads ready to run than the machine has
// processors, the machine is busy. The test makes it so with one spinning thread more than the
// processors: whatever else runs beside the test (CTest runs tests side by side), the count
// exceeds the processors. (That an idle machine is not busy cannot be asserted beside other
// tests.)
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "solver/machine_load.hpp"

namespace wheelsoil {
namespace {

TEST(MachineLoad, BusyWhileMoreThreadsRunThanProcessors) {
  const unsigned processors = std::thread::hardware_concurrency();
  ASSERT_GT(processors, 0u);
  std::atomic<bool> stop{false};
  std::vector<std::thread> spinners;
  for (unsigned k = 0; k <= processors; ++k)
    spinners.emplace_back([&stop] {
      while (!stop.load(std::memory_order_relaxed)) {
      }
    });
  // Within a few sample periods the sample sees them (the first may have been taken before).
  bool busy = false;
  for (int k = 0; k < 20 && !busy; ++k) {
    std::this_thread::sleep_for(MachineLoad::kSamplePeriod + std::chrono::milliseconds(5));
    busy = MachineLoad::busy();
  }
  stop = true;
  for (std::thread& t : spinners) t.join();
  EXPECT_TRUE(busy) << "with " << processors + 1 << " threads spinning on " << processors
                    << " processors";
}

}  // namespace
}  // namespace wheelsoil
