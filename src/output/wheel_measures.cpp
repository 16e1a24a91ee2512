#include "output/wheel_measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wheelsoil {

namespace {

// The cumulative trapezoidal integral of v over t.
std::vector<double> cumulative(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> c(t.size(), 0.0);
  for (std::size_t k = 1; k < t.size(); ++k) c[k] = c[k - 1] + 0.5 * (v[k] + v[k - 1]) * (t[k] - t[k - 1]);
  return c;
}

// The integral from t[0] to tq (t[0] <= tq <= t.back()) of the piecewise-linear v.
double integral_to(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& c, double tq) {
  const std::size_t k = std::size_t(std::upper_bound(t.begin(), t.end(), tq) - t.begin());
  if (k == 0) return 0.0;
  if (k >= t.size()) return c.back();
  const double h = t[k] - t[k - 1], s = h > 0.0 ? (tq - t[k - 1]) / h : 0.0;
  const double vq = v[k - 1] + s * (v[k] - v[k - 1]);
  return c[k - 1] + 0.5 * (v[k - 1] + vq) * (tq - t[k - 1]);
}

double integral_between(const std::vector<double>& t, const std::vector<double>& v, double from, double to) {
  const std::vector<double> c = cumulative(t, v);
  return integral_to(t, v, c, to) - integral_to(t, v, c, from);
}

}  // namespace

std::optional<FilteredPeak> filtered_peak(const std::vector<double>& t, const std::vector<double>& numerator,
                                          const std::vector<double>* denominator, double width) {
  if (t.size() < 2) return std::nullopt;
  const std::vector<double> cn = cumulative(t, numerator);
  std::vector<double> cd;
  if (denominator) cd = cumulative(t, *denominator);
  std::optional<FilteredPeak> best;
  for (double tc : t) {
    const double lo = tc - 0.5 * width, hi = tc + 0.5 * width;
    if (lo < t.front() || hi > t.back()) continue;
    const double num = integral_to(t, numerator, cn, hi) - integral_to(t, numerator, cn, lo);
    const double den = denominator ? integral_to(t, *denominator, cd, hi) - integral_to(t, *denominator, cd, lo) : width;
    if (!(den != 0.0)) continue;
    const double value = num / den;
    if (!best || value > best->value) best = FilteredPeak{value, tc};
  }
  return best;
}

std::string hourglass_load_warning(const nlohmann::json& results) {
  const auto peak = results.find("peak_hourglass_load_share_filtered");
  if (peak == results.end() || !peak->is_number() || !(peak->get<double>() > kHourglassLoadShareLimit)) return "";
  const auto mean = results.find("mean_hourglass_load_share");
  char text[400];
  std::snprintf(text, sizeof text,
                "the hour-glass forces of the contact nodes carry %.0f %% of the wheel's load at their peak (5 ms "
                "mean; %.0f %% over the mean drag's window), above %.0f %%: the wheel rides partly on the spurious "
                "stiffness of the hour-glass control, not on the soil (docs/model.md 2.7, 2.9)",
                100 * peak->get<double>(), mean != results.end() && mean->is_number() ? 100 * mean->get<double>() : 0.0,
                100 * kHourglassLoadShareLimit);
  return text;
}

std::string edge_penetration_warning(const nlohmann::json& results) {
  const auto depth = results.find("max_edge_penetration"), sinkage = results.find("peak_sinkage");
  if (depth == results.end() || !depth->is_number()) return "";
  const double d = depth->get<double>(), z = sinkage != results.end() && sinkage->is_number() ? sinkage->get<double>() : 0.0;
  if (!(d > std::max(kEdgePenetrationFraction * z, kEdgePenetrationFloor))) return "";
  char text[480];
  std::snprintf(text, sizeof text,
                "a surface edge passed %.3g mm into the rim between its nodes at t = %.4g s (%.0f %% of the peak "
                "sinkage, %.3g mm): the contact holds the soil's nodes on the rim, not its edges, so there the load "
                "was carried by too few nodes, or none, and the rim cut into the soil between them "
                "(docs/model.md 5.2); a finer surface row (domain.refine) shortens the edges",
                1e3 * d, results.value("t_max_edge_penetration", 0.0), z > 0.0 ? 100.0 * d / z : 0.0, 1e3 * z);
  return text;
}

void WheelMeasures::add(const HistoryRecord& row) {
  const double t = row.time(), vertical = row.value(prefix_, "vertical_force");
  const bool contact = row.value(prefix_, "n_contact") > 0;
  if (t_contact_ < 0.0 && contact) t_contact_ = t, t_before_contact_ = t_.empty() ? t : t_.back();
  if (t_contact_ >= 0.0 && t_arrest_ < 0.0 && t > t_contact_ && row.value(prefix_, "vy_w") <= 0.0) t_arrest_ = t;
  if (const double d = row.value(prefix_, "edge_penetration"); d > max_edge_penetration_)
    max_edge_penetration_ = d, t_max_edge_penetration_ = t;
  if (const double z = row.value(prefix_, "sinkage"); z > peak_sinkage_) peak_sinkage_ = z;
  t_.push_back(t);
  drag_.push_back(row.value(prefix_, "drag"));
  // The drag ratio's denominator (soil_contact_interface.cpp): a gear's vertical force in contact
  // (0 in flight, where the drag is 0 too), the axle load otherwise.
  load_.push_back(gear_weight_ > 0.0 ? (contact ? vertical : 0.0) : load_per_width_);
  vertical_.push_back(vertical);
  strut_.push_back(gear_weight_ > 0.0 ? row.value(prefix_, "strut_force") : 0.0);
  const double share = row.value(prefix_, "hourglass_load_share");
  hourglass_.push_back(std::isfinite(share) ? share * vertical : 0.0);
}

void WheelMeasures::add_results(nlohmann::json& results) const {
  results["max_edge_penetration"] = max_edge_penetration_;  // with or without a contact node
  results["t_max_edge_penetration"] = t_max_edge_penetration_;
  results["peak_sinkage"] = peak_sinkage_;
  if (t_contact_ < 0.0 || t_.size() < 2) return;
  const double from = t_contact_ + kMeanDragDelay, to = t_.back();
  results["mean_drag_window"] = {from, to};
  const double load = from < to ? integral_between(t_, load_, from, to) : 0.0;
  results["mean_drag_ratio"] =
      load != 0.0 ? nlohmann::json(integral_between(t_, drag_, from, to) / load) : nlohmann::json(nullptr);
  const double vertical = from < to ? integral_between(t_, vertical_, from, to) : 0.0;
  results["mean_hourglass_load_share"] =
      vertical != 0.0 ? nlohmann::json(integral_between(t_, hourglass_, from, to) / vertical) : nlohmann::json(nullptr);
  const std::optional<FilteredPeak> share = filtered_peak(t_, hourglass_, &vertical_, kPeakFilterWidth);
  results["peak_hourglass_load_share_filtered"] = share ? nlohmann::json(share->value) : nlohmann::json(nullptr);
  const std::optional<FilteredPeak> drag = filtered_peak(t_, drag_, &load_, kPeakFilterWidth);
  results["peak_drag_ratio_filtered"] = drag ? nlohmann::json(drag->value) : nlohmann::json(nullptr);
  results["t_peak_drag_filtered"] = drag ? nlohmann::json(drag->time) : nlohmann::json(nullptr);
  const bool window = t_contact_ + kTouchdownWindow <= to;
  const double drag_impulse = window ? integral_between(t_, drag_, t_contact_, t_contact_ + kTouchdownWindow) : 0.0;
  results["touchdown_impulse"] = window ? nlohmann::json(drag_impulse) : nlohmann::json(nullptr);
  results["touchdown_impulse_total"] = window ? nlohmann::json(drag_impulse * width_) : nlohmann::json(nullptr);
  const bool arrested = t_arrest_ >= 0.0;
  // From the last row before the contact, where the soil's force is zero: the first step's force
  // counts whole, as the update that used it.
  const double impulse = arrested ? integral_between(t_, vertical_, t_before_contact_, t_arrest_) : 0.0;
  results["touchdown_vertical_impulse"] = arrested ? nlohmann::json(impulse) : nlohmann::json(nullptr);
  results["touchdown_vertical_impulse_total"] = arrested ? nlohmann::json(impulse * width_) : nlohmann::json(nullptr);
  results["touchdown_duration"] = arrested ? nlohmann::json(t_arrest_ - t_contact_) : nlohmann::json(nullptr);
  if (!(gear_weight_ > 0.0)) return;
  std::vector<double> load_factor(t_.size());
  for (std::size_t k = 0; k < t_.size(); ++k) load_factor[k] = vertical_[k] * width_ / gear_weight_;
  results["peak_load_factor"] = *std::max_element(load_factor.begin(), load_factor.end());
  const std::optional<FilteredPeak> lf = filtered_peak(t_, load_factor, nullptr, kPeakFilterWidth);
  results["peak_load_factor_filtered"] = lf ? nlohmann::json(lf->value) : nlohmann::json(nullptr);
  const std::optional<FilteredPeak> strut = filtered_peak(t_, strut_, nullptr, kPeakFilterWidth);
  results["peak_strut_force_filtered"] = strut ? nlohmann::json(strut->value) : nlohmann::json(nullptr);
}

void WheelMeasures::visit(Archive& a) {
  for (std::vector<double>* v : {&t_, &drag_, &load_, &vertical_, &strut_, &hourglass_})
    a.array("wheel_measures.series", *v, true);
  a.value("wheel_measures.t_contact", t_contact_);
  a.value("wheel_measures.t_arrest", t_arrest_);
  a.value("wheel_measures.t_before_contact", t_before_contact_);
  for (double* v : {&max_edge_penetration_, &t_max_edge_penetration_, &peak_sinkage_}) a.value("wheel_measures.value", *v);
}

}  // namespace wheelsoil
