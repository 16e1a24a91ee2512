#include "solver/row_balance.hpp"

#include <algorithm>
#include <cmath>

namespace wheelsoil {

void RowBalance::reset(std::size_t rows, std::size_t members) {
  members = std::max<std::size_t>(members, 1);
  rows_ = rows;
  start_.assign(members + 1, 0);
  for (std::size_t m = 0; m <= members; ++m) start_[m] = team_slice(rows, m, members).begin;
  seconds_.assign(members, 0.0);
  speed_.assign(members, 0.0);
}

void RowBalance::rebalance() {
  const std::size_t n = members();
  if (n < 2 || rows_ < n) return;  // one member, or too few rows for one each: equal bands
  for (std::size_t m = 0; m < n; ++m) {
    const double rows = double(start_[m + 1] - start_[m]);
    if (!(seconds_[m] > 0.0)) continue;  // a clock too coarse for this band: speed as before
    const double latest = rows / seconds_[m];
    speed_[m] =
        speed_[m] > 0.0 ? (1.0 - kLatestWeight) * speed_[m] + kLatestWeight * latest : latest;
  }
  double total = 0.0;
  for (double s : speed_) total += s;
  if (std::any_of(speed_.begin(), speed_.end(), [](double s) { return !(s > 0.0); }) ||
      !std::isfinite(total))
    return;
  // Member m starts where the members before it, at their speeds, take their share of the rows;
  // each keeps at least one row.
  double before = 0.0;
  for (std::size_t m = 1; m < n; ++m) {
    before += speed_[m - 1];
    const auto share = std::size_t(std::llround(double(rows_) * (before / total)));
    start_[m] = std::clamp(share, start_[m - 1] + 1, rows_ - (n - m));
  }
}

}  // namespace wheelsoil
