#pragma once
// The settlement of the soil's bottom under the wheel's path (results.bottom_settlement) and
// whether the bottom is still sinking at the end of a run (model.md 4.5, 10).
//
// A transmitting bottom without a firm base has no static stiffness: under a sustained load the
// whole block sinks into it, and the sinkage and the rut report that drift. These measures let a
// run show it.
#include <optional>
#include <string>
#include <vector>

#include "solver/soil_model.hpp"

namespace wheelsoil {

// The mean vertical displacement (y down: > 0 is settlement) of the bottom nodes (j = jmax)
// whose initial x lies between x_from and x_to (either order), m; the bottom node nearest x_to
// when none does.
double bottom_settlement(const SoilModel& soil, double x_from, double x_to);

// The settlement of the bottom sampled in time (one sample a history row).
struct BottomSettlementHistory {
  std::vector<double> time, settlement;
  void add(double t, double s) { time.push_back(t), settlement.push_back(s); }
  // The mean rate over the last tenth of the samples' time span, m/s (> 0: sinking); nothing
  // with fewer than two samples in it.
  std::optional<double> final_rate() const;
};

// The drift rule: the bottom is still sinking when, at its final rate, it would settle more than
// kBottomDriftFraction of the wheel's peak sinkage (at least kBottomDriftFloor) over a run as long
// as this one. The warning names the rate, what it adds, and the remedy; empty when it does not
// apply.
inline constexpr double kBottomDriftFraction = 0.1;
inline constexpr double kBottomDriftFloor = 1e-3;  // m
std::string bottom_drift_warning(double final_rate, double run_time, double peak_sinkage,
                                 bool firm_base);

}  // namespace wheelsoil
