#pragma once
// Progress of a run on a terminal: simulated time, percentage, steps per second, ETA, at most
// four times a second, on one line of stderr.
#include <algorithm>
#include <chrono>
#include <cstdio>

namespace wheelsoil {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), start_(clock::now()), last_(start_) {}
  void update(double t, double end_time, long long steps) {
    if (!enabled_) return;
    const auto now = clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double fraction = std::min(1.0, t / end_time);
    const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r  t = %.5f s (%5.1f %%)  %8.0f steps/s  ETA %5.0f s ", t, 100.0 * fraction,
                 double(steps) / std::max(wall, 1e-9), eta);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  bool enabled_;
  clock::time_point start_, last_;
};

}  // namespace wheelsoil
