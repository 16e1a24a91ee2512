#include "solver/thread_team.hpp"

#include "solver/machine_load.hpp"

namespace wheelsoil {

namespace {

// One short wait of a spinning thread: the processor's pause instruction, which tells it that
// the thread spins (it saves power and lets a sibling hardware thread run).
inline void pause_processor() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Returns once `a` no longer holds `old`: spins for up to kSpinningWait unless the machine is
// busy, then yields the processor for up to kYieldingWait (the clock read every 16 looks), then
// sleeps until a notify. A yield that finds no other thread to run returns at once.
void wait_while_equal(const std::atomic<std::uint32_t>& a, std::uint32_t old) {
  if (a.load(std::memory_order_acquire) != old) return;
  const auto start = std::chrono::steady_clock::now();
  const auto stop_spinning =
      MachineLoad::busy() ? start : start + std::chrono::nanoseconds(ThreadTeam::kSpinningWait);
  const auto give_up = start + ThreadTeam::kYieldingWait;
  bool spinning = true;
  for (unsigned k = 1; a.load(std::memory_order_acquire) == old; ++k) {
    if (k % 16 == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now > give_up) {
        a.wait(old, std::memory_order_acquire);
        return;
      }
      spinning = now < stop_spinning;
    }
    if (spinning)
      pause_processor();
    else
      std::this_thread::yield();
  }
}

}  // namespace

ThreadTeam::~ThreadTeam() {
  resize(1);
}

void ThreadTeam::resize(std::size_t members) {
  if (members == 0) members = 1;
  if (members == members_) return;
  if (!workers_.empty()) {
    stopping_ = true;
    started_.fetch_add(1, std::memory_order_release);
    started_.notify_all();
    for (std::thread& w : workers_) w.join();
    workers_.clear();
    stopping_ = false;
  }
  members_ = members;
  errors_.assign(members, nullptr);
  workers_.reserve(members - 1);
  const std::uint32_t runs = started_.load(std::memory_order_relaxed);
  for (std::size_t m = 1; m < members; ++m)
    workers_.emplace_back([this, m, runs] { serve(m, runs); });
}

void ThreadTeam::serve(std::size_t member, std::uint32_t seen) {
  // `seen`: the count of runs when resize() started this thread; the next run changes it.
  while (true) {
    wait_while_equal(started_, seen);
    seen = started_.load(std::memory_order_acquire);
    if (stopping_) return;
    call_task(member);
    finished_.fetch_add(1, std::memory_order_acq_rel);
    finished_.notify_one();
  }
}

void ThreadTeam::call_task(std::size_t member) noexcept {
  try {
    call_(task_, member);
    errors_[member] = nullptr;
  } catch (...) {
    errors_[member] = std::current_exception();
    // The other members may wait for this one at a barrier: release them, and every later
    // barrier of this run (the run's results are not used: run() throws).
    abandoned_.store(true, std::memory_order_release);
    barrier_passed_.fetch_add(1, std::memory_order_release);
    barrier_passed_.notify_all();
  }
}

void ThreadTeam::run_erased(void* task, Call call) {
  task_ = task;
  call_ = call;
  finished_.store(0, std::memory_order_relaxed);
  barrier_arrived_.store(0, std::memory_order_relaxed);
  abandoned_.store(false, std::memory_order_relaxed);
  started_.fetch_add(1, std::memory_order_release);
  started_.notify_all();
  call_task(0);
  const auto workers = std::uint32_t(members_ - 1);
  for (std::uint32_t done; (done = finished_.load(std::memory_order_acquire)) != workers;)
    wait_while_equal(finished_, done);
  for (std::exception_ptr& e : errors_)
    if (e) {
      const std::exception_ptr first = e;
      for (std::exception_ptr& other : errors_) other = nullptr;
      std::rethrow_exception(first);
    }
}

void ThreadTeam::barrier() {
  if (members_ == 1) return;
  const std::uint32_t passed = barrier_passed_.load(std::memory_order_acquire);
  // After `passed`: a throw that released the barrier before that load is seen here, and one
  // after it changes barrier_passed_ from `passed`.
  if (abandoned_.load(std::memory_order_acquire)) return;
  if (barrier_arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == members_) {
    barrier_arrived_.store(0, std::memory_order_relaxed);
    barrier_passed_.fetch_add(1, std::memory_order_release);
    barrier_passed_.notify_all();
  } else {
    wait_while_equal(barrier_passed_, passed);  // or until a member's task threw
  }
}

}  // namespace wheelsoil
