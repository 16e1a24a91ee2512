#include "solver/machine_load.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <system_error>
#include <thread>

namespace wheelsoil {

namespace {

std::atomic<bool> busy_at_last_sample{false};
std::atomic<long long> next_sample_ns{0};  // steady_clock time of the next sample

long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

bool MachineLoad::sample() {
  // /proc/loadavg: "0.52 0.58 0.59 3/467 12345": the fourth field is running/total. Read with
  // the system calls alone, into the stack: nothing is allocated in the time loop.
  char text[128];
  const int fd = ::open("/proc/loadavg", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const ssize_t size = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (size <= 0) return false;
  const char* p = text;
  const char* end = text + size;
  for (int field = 0; field < 3 && p != end; ++field) {
    p = std::find(p, end, ' ');
    if (p != end) ++p;
  }
  long running = 0;
  const auto [after, error] = std::from_chars(p, end, running);
  static const unsigned processors = std::thread::hardware_concurrency();
  return error == std::errc() && after != end && *after == '/' && processors > 0 &&
         running > long(processors);
}

bool MachineLoad::busy() {
  const long long now = now_ns();
  long long next = next_sample_ns.load(std::memory_order_relaxed);
  const long long period = std::chrono::nanoseconds(kSamplePeriod).count();
  if (now >= next &&
      next_sample_ns.compare_exchange_strong(next, now + period, std::memory_order_relaxed))
    busy_at_last_sample.store(sample(), std::memory_order_relaxed);
  return busy_at_last_sample.load(std::memory_order_relaxed);
}

}  // namespace wheelsoil
