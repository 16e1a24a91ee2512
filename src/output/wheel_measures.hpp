#pragma once
// What a user reads of a wheel's run, defined once (model.md 10.1) and used by the summary, the
// report, sweep.csv and every study:
//  - the mean drag ratio: the time integral of the drag over that of the wheel's vertical load
//    (the soil's vertical force on a landing gear's tire, the axle load P_y otherwise), from
//    kMeanDragDelay after the first contact to the end of the run;
//  - filtered peaks: the largest centred moving mean over kPeakFilterWidth of the drag ratio (the
//    ratio of the window's integrals, as the mean), and of a landing gear's load factor and
//    strut force; the raw single-row peaks stay beside them (peak_drag_ratio, ...);
//  - the hour-glass forces' share of the wheel's load: the time integral of the vertical force that
//    the hour-glass forces of the contact nodes hold over that of the soil's vertical force, over
//    the mean drag's window (mean_hourglass_load_share) and the largest over a 5 ms window
//    (peak_hourglass_load_share_filtered);
//  - the largest depth to which a surface edge passes through the rim between its nodes
//    (max_edge_penetration, with its time);
//  - the touch-down impulse: the time integral of the drag over the first kTouchdownWindow after
//    the first contact (the converging measure of the impact, where the raw peak drag depends on
//    the time step: docs/reference-landing.md);
//  - the touch-down vertical impulse: the time integral of the soil's vertical force on the wheel
//    from the last row before the first contact (where that force is zero) to the first row at
//    which the wheel no longer descends (vy_w <= 0), and the duration from the first contact to
//    that row.
// The integrals are the trapezoidal rule over the history rows: exact for the piecewise-linear
// history the rows describe.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/history_record.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

inline constexpr double kMeanDragDelay = 0.010;    // s after the first contact
inline constexpr double kPeakFilterWidth = 0.005;  // s, centred moving mean
inline constexpr double kTouchdownWindow = 0.005;  // s after the first contact

// The mean of a piecewise-linear series over [t - width/2, t + width/2] at each sample whose
// window lies inside the series (none fits: nothing), as the integral of `numerator` over that of
// `denominator` (both per sample) when the denominator is given, else over the width.
struct FilteredPeak {
  double value, time;
};
std::optional<FilteredPeak> filtered_peak(const std::vector<double>& t, const std::vector<double>& numerator,
                                          const std::vector<double>* denominator, double width);

// The warning of a surface edge that passes through the rim between its nodes (the contact is node
// to rim, model.md 5.2): the largest such depth of the run above kEdgePenetrationFraction of the
// wheel's peak sinkage and above kEdgePenetrationFloor, or "".
inline constexpr double kEdgePenetrationFraction = 0.10;
inline constexpr double kEdgePenetrationFloor = 1e-3;  // m
std::string edge_penetration_warning(const nlohmann::json& results);

// The warning of a wheel that rides on hour-glass forces: their 5 ms peak share of its load above
// kHourglassLoadShareLimit (the 10 % of the hour-glass energy rule, applied to the load), or "".
inline constexpr double kHourglassLoadShareLimit = 0.10;
std::string hourglass_load_warning(const nlohmann::json& results);

class WheelMeasures {
 public:
  // `load_per_width`: the axle load P_y per unit width (the drag ratio's denominator of a wheel
  // that is not on a gear); `gear_weight`: (m_s + m_w) g of a gear's share, N (0: no gear);
  // `width`: the tire's, m; `prefix`: of the wheel's history columns (InstanceName::prefix).
  WheelMeasures(double load_per_width, double gear_weight, double width, std::string prefix = "")
      : load_per_width_(load_per_width), gear_weight_(gear_weight), width_(width), prefix_(std::move(prefix)) {}
  // Takes a history row of a run with a wheel.
  void add(const HistoryRecord& row);
  // The results above (the edge penetration and the peak sinkage always; the rest not before the
  // first contact).
  void add_results(nlohmann::json& results) const;
  void visit(Archive& a);
  // The largest sinkage of the rows so far, m.
  double peak_sinkage() const { return peak_sinkage_; }

 private:
  double load_per_width_, gear_weight_, width_;
  std::string prefix_;
  std::vector<double> t_, drag_, load_, vertical_, strut_, hourglass_;
  double t_contact_ = -1.0, t_arrest_ = -1.0, t_before_contact_ = -1.0;
  double max_edge_penetration_ = 0.0, t_max_edge_penetration_ = 0.0, peak_sinkage_ = 0.0;
};

}  // namespace wheelsoil
