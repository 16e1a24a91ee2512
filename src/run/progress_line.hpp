#pragma once
// Progress of a run on stderr: simulated time, percentage, steps per second, ETA. On a terminal
// one line rewritten at most four times a second; when stderr is a file or a pipe (a run logged
// to a file), one full line every 10 s of wall time, so that a log shows the run is alive.
#include <algorithm>
#include <chrono>
#include <cstdio>

namespace wheelsoil {

enum class ProgressMode { off, terminal, log };

class ProgressLine {
 public:
  using clock = std::chrono::steady_clock;
  explicit ProgressLine(ProgressMode mode, std::FILE* out = stderr,
                        clock::duration log_every = std::chrono::seconds(10))
      : mode_(mode), out_(out), every_(mode == ProgressMode::terminal ? std::chrono::milliseconds(250) : log_every),
        start_(clock::now()), last_(start_) {}
  void update(double t, double end_time, long long steps) {
    if (mode_ == ProgressMode::off) return;
    const auto now = clock::now();
    if (now - last_ < every_) return;
    last_ = now;
    printed_ = true;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double fraction = std::min(1.0, t / end_time);
    const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
    const bool terminal = mode_ == ProgressMode::terminal;
    std::fprintf(out_, "%s  t = %.5f s (%5.1f %%)  %8.0f steps/s  ETA %5.0f s %s", terminal ? "\r" : "wheelsoil: progress:",
                 t, 100.0 * fraction, double(steps) / std::max(wall, 1e-9), eta, terminal ? "" : "\n");
    std::fflush(out_);
  }
  void finish() {
    if (mode_ == ProgressMode::terminal && printed_) std::fprintf(out_, "\n");
  }

 private:
  ProgressMode mode_;
  std::FILE* out_;
  clock::duration every_;
  bool printed_ = false;
  clock::time_point start_, last_;
};

}  // namespace wheelsoil
