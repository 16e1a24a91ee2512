#include "run/mesh_quality_tracker.hpp"

#include <algorithm>
#include <cstdio>

namespace wheelsoil {

namespace {

bool passes(double min_angle, double max_angle, double aspect) {
  return min_angle >= kDegradedCornerAngleDeg && max_angle <= 180.0 - kDegradedCornerAngleDeg &&
         aspect <= kDegradedAspectRatio;
}

}  // namespace

void MeshQualityTracker::observe(double time, const SoilModel& soil, std::optional<double> wheel_x) {
  const std::uint64_t measurements = soil.quality_measurements();
  if (measurements == seen_) return;
  seen_ = measurements;
  const SoilModel::MeshQuality q = soil.mesh_quality();
  min_angle_ = std::min(min_angle_, q.min_corner_angle_deg);
  max_angle_ = std::max(max_angle_, q.max_corner_angle_deg);
  max_aspect_ = std::max(max_aspect_, q.max_aspect_ratio);
  if (first_degraded_time_ < 0.0 && !passes(q.min_corner_angle_deg, q.max_corner_angle_deg, q.max_aspect_ratio))
    first_degraded_time_ = time;
  if (worst_element_ >= 0 && !(q.min_scaled_jacobian < min_sine_)) return;
  min_sine_ = q.min_scaled_jacobian;
  const std::size_t e = q.worst_element, imax = std::size_t(soil.mesh().imax);
  worst_element_ = std::int64_t(e);
  worst_i_ = int(e % imax), worst_j_ = int(e / imax);
  worst_time_ = time;
  worst_angle_ = q.worst_corner_angle_deg;
  worst_has_wheel_ = wheel_x.has_value();
  worst_offset_ = wheel_x ? q.worst_centroid_x - *wheel_x : 0.0;
}

bool MeshQualityTracker::degraded() const { return first_degraded_time_ >= 0.0; }

void MeshQualityTracker::inverted(double time, std::size_t element, int i, int j, double element_x,
                                  std::optional<double> wheel_x) {
  if (first_degraded_time_ < 0.0) first_degraded_time_ = time;
  min_sine_ = std::min(min_sine_, 0.0);
  worst_element_ = std::int64_t(element), worst_i_ = i, worst_j_ = j, worst_time_ = time;
  worst_angle_ = 180.0;  // a reflex corner: J_k <= 0
  worst_has_wheel_ = wheel_x.has_value();
  worst_offset_ = wheel_x ? element_x - *wheel_x : 0.0;
}

void MeshQualityTracker::add_results(nlohmann::json& results) const {
  if (seen_ == 0) return;
  results["min_corner_angle"] = min_angle_;
  results["max_corner_angle"] = max_angle_;
  results["max_aspect_ratio"] = max_aspect_;
  results["min_scaled_jacobian"] = min_sine_;
}

std::string MeshQualityTracker::warning() const {
  if (!degraded()) return "";
  char where[160] = "";
  if (worst_has_wheel_)
    std::snprintf(where, sizeof where, ", %.3g m %s the wheel's centre", std::abs(worst_offset_),
                  worst_offset_ < 0.0 ? "behind" : "ahead of");
  char angle[64];
  std::snprintf(angle, sizeof angle, "%.3g deg", worst_angle_);
  const std::string corner = min_sine_ <= 0.0 ? std::string("inverted (a corner Jacobian not positive)") : angle;
  char text[900];
  std::snprintf(text, sizeof text,
                "the mesh degraded from t = %.4g s: corner angles reached %.3g deg and %.4g deg and an aspect ratio "
                "of %.3g (thresholds: a corner below %.0f or above %.0f deg, an aspect ratio above %.0f); the worst "
                "corner, %s, was in element %lld (i=%d, j=%d) at t = %.4g s%s. Forces and stresses there "
                "come from distorted elements, and the hour-glass forces of slivers can carry load "
                "(docs/model.md 2.9)",
                first_degraded_time_, min_angle_, max_angle_, max_aspect_, kDegradedCornerAngleDeg,
                180.0 - kDegradedCornerAngleDeg, kDegradedAspectRatio, corner.c_str(), (long long)worst_element_,
                worst_i_, worst_j_, worst_time_, where);
  return text;
}

void MeshQualityTracker::visit(Archive& a) {
  a.value("quality.seen", seen_);
  for (double* v : {&min_angle_, &max_angle_, &max_aspect_, &min_sine_, &worst_time_, &worst_angle_,
                    &worst_offset_, &first_degraded_time_})
    a.value("quality.value", *v);
  a.value("quality.worst_element", worst_element_);
  a.value("quality.worst_i", worst_i_);
  a.value("quality.worst_j", worst_j_);
  a.value("quality.worst_has_wheel", worst_has_wheel_);
}

}  // namespace wheelsoil
