#include "run/ale_remapper.hpp"

#include <algorithm>

namespace wheelsoil {

AleRemapper::AleRemapper(const SoilModel& soil, AleSettings settings)
    : motion_(soil.mesh(), settings),
      rules_(std::size_t(soil.mesh().imax + 1)),
      x_(soil.node_count()),
      y_(soil.node_count()) {}

void AleRemapper::after_step(long long steps, SoilModel& soil,
                             const std::vector<const SoilContactInterface*>& contacts, double* vx, double* vy) {
  const AleSettings& s = motion_.settings();
  const bool counted = s.every > 0 && steps % s.every == 0;
  bool triggered = false;
  if (soil.quality_measurements() != quality_seen_) {
    quality_seen_ = soil.quality_measurements();
    triggered = s.trigger_angle_deg > 0.0 && soil.mesh_quality().min_corner_angle_deg < s.trigger_angle_deg;
  }
  for (std::size_t n = 0; n < soil.node_count(); ++n) x_[n] = soil.x(n), y_[n] = soil.y(n);
  if (!counted && !triggered) triggered = motion_.moved_beyond_trigger(x_.data(), y_.data());
  if (!counted && !triggered) return;
  const int imax = soil.mesh().imax;
  // The ends of the edges a wheel holds at an edge point stay; every other surface node slides
  // (solver/ale_mesh_motion.hpp).
  for (int i = 0; i <= imax; ++i) rules_[std::size_t(i)] = SurfaceNodeRule::free;
  for (const SoilContactInterface* contact : contacts)
    for (int i = 0; i < imax; ++i)
      if (contact->edge_held(i)) rules_[std::size_t(i)] = rules_[std::size_t(i) + 1] = SurfaceNodeRule::held;
  motion_.relocate(rules_, x_, y_);
  const SoilModel::RemapOutcome out = soil.remap_to(x_.data(), y_.data(), vx, vy);
  motion_.mark_remapped(x_, y_);
  ++record_.remaps;
  if (triggered && !counted) ++record_.triggered;
  record_.returned_to_yield += out.returned_to_yield;
  record_.max_courant = std::max(record_.max_courant, out.courant);
}

}  // namespace wheelsoil
