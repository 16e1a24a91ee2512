#include "output/bottom_settlement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wheelsoil {

double bottom_settlement(const SoilModel& soil, double x_from, double x_to) {
  const StructuredMesh& m = soil.mesh();
  const double lo = std::min(x_from, x_to), hi = std::max(x_from, x_to);
  double sum = 0.0, nearest_distance = std::numeric_limits<double>::infinity(), nearest = 0.0;
  int count = 0;
  for (int i = 0; i <= m.imax; ++i) {
    const std::size_t n = m.node(i, m.jmax);
    const double x0 = m.x[n], uy = soil.nodes().uy[n];
    if (x0 >= lo && x0 <= hi) sum += uy, ++count;
    if (std::abs(x0 - x_to) < nearest_distance) nearest_distance = std::abs(x0 - x_to), nearest = uy;
  }
  return count > 0 ? sum / count : nearest;
}

std::optional<double> BottomSettlementHistory::final_rate() const {
  if (time.size() < 2) return std::nullopt;
  const double t_end = time.back(), t_from = t_end - 0.1 * (t_end - time.front());
  const auto first = std::lower_bound(time.begin(), time.end(), t_from);
  const std::size_t k = std::size_t(first - time.begin());
  if (k + 1 >= time.size() || !(t_end > time[k])) return std::nullopt;
  return (settlement.back() - settlement[k]) / (t_end - time[k]);
}

std::string bottom_drift_warning(double final_rate, double run_time, double peak_sinkage, bool firm_base) {
  const double added = final_rate * run_time;
  const double allowed = std::max(kBottomDriftFraction * peak_sinkage, kBottomDriftFloor);
  if (!(added > allowed)) return "";
  char text[640];
  std::snprintf(text, sizeof text,
                "the soil's bottom is still sinking at the end of the run (%.3g mm/s under the wheel's path over "
                "the last tenth of the run: %.3g mm over a run as long, more than %.0f %% of the wheel's peak "
                "sinkage, %.3g mm); the sinkage and the rut include that settlement: %s",
                1e3 * final_rate, 1e3 * added, 100 * kBottomDriftFraction, 1e3 * peak_sinkage,
                firm_base ? "the firm base has not come to rest (a run too short for the static settlement, or "
                            "a stratum deep below the domain: boundaries.firm_base_depth)"
                          : "the transmitting bottom has no static stiffness; give it a firm base "
                            "(boundaries.firm_base_depth) or make it fixed");
  return text;
}

}  // namespace wheelsoil
