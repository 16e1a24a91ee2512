#pragma once
// Whether the machine is busy: more threads ready to run than it has processors (the running
// count of /proc/loadavg against std::thread::hardware_concurrency). A ThreadTeam's waiting
// threads spin only on a machine that is not (thread_team.hpp). The count is read again at most
// every kSamplePeriod, by whichever thread asks first after it: reading it costs a few system
// calls, and the answer of the last read is kept between.
#include <chrono>

namespace wheelsoil {

class MachineLoad {
 public:
  static constexpr std::chrono::milliseconds kSamplePeriod{50};
  // Whether, at the last sample, more threads were ready to run than the machine has processors
  // (false where /proc/loadavg cannot be read).
  static bool busy();

 private:
  static bool sample();
};

}  // namespace wheelsoil
