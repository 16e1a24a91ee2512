#pragma once
// The threads of the soil step (docs/performance.md, "Waiting").
//
// An OpenMP runtime makes its idle threads either spin or sleep. Neither suits both an idle
// machine and a busy one:
//  - Spinning threads burn the time slices of a busy machine while the thread they wait for
//    waits for a core: two runs side by side each ran many times slower than alone.
//  - Sleeping threads must be woken at every parallel region and barrier. On a virtual machine a
//    sleeping processor is given back to the host, and waking it took 100-200 us here, several
//    times a step: two threads on an idle machine ran no faster than one.
// A ThreadTeam's waiting threads spin for up to kSpinningWait unless the machine is busy
// (machine_load.hpp), then yield their processor (sched_yield) for up to kYieldingWait, then
// sleep (std::atomic::wait). On an idle machine most waits at a step's barriers end while the
// thread spins, without a system call (a yield is one, which a virtual machine makes slow), and
// a yield that follows returns at once: the thread sees its signal within a microsecond. On a
// busy machine a waiting thread does not spin, and each yield hands the processor to a thread
// that has work, as sleeping would.
//
// The calling thread is member 0 of the team; the others are threads of the team's own, started
// by resize() and stopped by the destructor. run() calls task(member) on every member and
// returns when all are done; barrier(), called by every member inside a task, waits until all
// have reached it. An exception of a task is thrown again by run() (the first member's first);
// it also releases the members that wait at a barrier, and the barriers after it in that run
// wait no more, so that every member finishes the task.
// Not reentrant: one run() at a time, from one thread.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

namespace wheelsoil {

class ThreadTeam {
 public:
  // How long a waiting member yields before it sleeps: longer than the gaps between the
  // parallel parts of a step (the serial contact and outputs take tens of microseconds), much
  // shorter than a snapshot or a scheduler's time slice.
  static constexpr std::chrono::microseconds kYieldingWait{1000};
  // How long a waiting member spins before it yields, on a machine that is not busy: longer than
  // most waits at a barrier of a step (docs/performance.md, "Waiting"), short beside
  // a time slice.
  static constexpr std::chrono::microseconds kSpinningWait{20};

  ThreadTeam() = default;  // the calling thread alone
  explicit ThreadTeam(std::size_t members) { resize(members); }
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  // Starts or stops threads so that the team has `members` members (at least 1).
  void resize(std::size_t members);
  std::size_t size() const { return members_; }

  template <class Task>
  void run(Task& task) {
    if (members_ == 1) return task(std::size_t(0));
    run_erased(&task, [](void* t, std::size_t member) { (*static_cast<Task*>(t))(member); });
  }
  void barrier();

 private:
  using Call = void (*)(void*, std::size_t);
  void run_erased(void* task, Call call);
  void serve(std::size_t member, std::uint32_t seen);
  void call_task(std::size_t member) noexcept;

  std::size_t members_ = 1;
  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;  // one per member, of the last run
  void* task_ = nullptr;
  Call call_ = nullptr;
  bool stopping_ = false;
  std::atomic<std::uint32_t> started_{0};   // run() count: a change starts the workers
  std::atomic<std::uint32_t> finished_{0};  // workers done with the current run
  std::atomic<std::uint32_t> barrier_arrived_{0};
  std::atomic<std::uint32_t> barrier_passed_{0};  // barrier count: a change releases the members
  std::atomic<bool> abandoned_{false};            // a task of the current run threw
};

// The part [begin, end) of `count` items that member `member` of a team of `members` takes:
// contiguous slices in member order.
struct TeamSlice {
  std::size_t begin, end;
};
inline TeamSlice team_slice(std::size_t count, std::size_t member, std::size_t members) {
  return {count * member / members, count * (member + 1) / members};
}

}  // namespace wheelsoil
