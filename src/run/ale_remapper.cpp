#include "run/ale_remapper.hpp"

#include <algorithm>
#include <stdexcept>

namespace wheelsoil {

void AleRemapper::WheelProjection::onto_surface(double& x, double& y) const {
  const SurfaceProximity p = surface->proximity(x, y);
  x += p.to_surface_x, y += p.to_surface_y;
}

AleRemapper::AleRemapper(const SoilModel& soil, AleSettings settings)
    : motion_(soil.mesh(), settings),
      rules_(std::size_t(soil.mesh().imax + 1)),
      x_(soil.node_count()),
      y_(soil.node_count()) {}

void AleRemapper::after_step(long long steps, SoilModel& soil, const SoilContactInterface* contact, double* vx,
                             double* vy) {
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
  for (int i = 0; i <= imax; ++i) rules_[std::size_t(i)] = SurfaceNodeRule{};
  if (contact) {
    wheel_projection_.surface = &contact->wheel().surface();
    for (int i = 0; i <= imax; ++i) {
      if (contact->in_contact(i)) rules_[std::size_t(i)] = {SurfaceNodeRule::Kind::on_body, &wheel_projection_};
      if (i < imax && contact->edge_held(i))
        rules_[std::size_t(i)].kind = rules_[std::size_t(i) + 1].kind = SurfaceNodeRule::Kind::held;
    }
  }
  motion_.relocate(rules_, x_, y_);
  const SoilModel::RemapOutcome out = soil.remap_to(x_.data(), y_.data(), vx, vy);
  motion_.mark_remapped(x_, y_);
  ++record_.remaps;
  if (triggered && !counted) ++record_.triggered;
  record_.returned_to_yield += out.returned_to_yield;
  record_.max_courant = std::max(record_.max_courant, out.courant);
}

}  // namespace wheelsoil
