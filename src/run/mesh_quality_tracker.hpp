#pragma once
// The worst shape the soil's elements took over a run (model.md 2.9, 11): the smallest corner
// angle, the largest, the largest aspect ratio and the smallest scaled Jacobian, with where and
// when the scaled Jacobian was smallest; the run's `mesh_quality` is "degraded" once an element
// passes a threshold. Read once per measurement of the soil model (SoilModel::kQualityEvery).
#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/soil_model.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

// Thresholds of a degraded mesh: a corner below 10 deg or above 170 deg (a scaled Jacobian below
// sin 10 deg = 0.174), or an aspect ratio l_max^2 / A above 100 (the slivers of a tangled top row
// reach 100-1000; an element of a packed grid stays below 20).
inline constexpr double kDegradedCornerAngleDeg = 10.0;
inline constexpr double kDegradedAspectRatio = 100.0;

class MeshQualityTracker {
 public:
  // Takes the soil's latest measurement if it is new; `wheel_x` (the wheel centre's x, or
  // nothing) places the worst element relative to the wheel.
  void observe(double time, const SoilModel& soil, std::optional<double> wheel_x);
  bool degraded() const;
  // An element inverted at `time` (the run stops): the mesh is degraded there, at its worst.
  void inverted(double time, std::size_t element, int i, int j, double element_x, std::optional<double> wheel_x);
  // results.min_corner_angle, max_corner_angle, max_aspect_ratio, min_scaled_jacobian.
  void add_results(nlohmann::json& results) const;
  // The warning of a degraded mesh (empty when it is not): where, when, how bad.
  std::string warning() const;
  void visit(Archive& a);

 private:
  std::uint64_t seen_ = 0;  // the soil's measurements taken
  double min_angle_ = 90.0, max_angle_ = 90.0, max_aspect_ = 1.0, min_sine_ = 1.0;
  // The element of the smallest scaled Jacobian, when, and its centroid's x less the wheel's.
  std::int64_t worst_element_ = -1;
  int worst_i_ = 0, worst_j_ = 0;
  double worst_time_ = 0.0, worst_angle_ = 90.0, worst_offset_ = 0.0;
  bool worst_has_wheel_ = false;
  double first_degraded_time_ = -1.0;
};

}  // namespace wheelsoil
