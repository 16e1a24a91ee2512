#include "gear/sprung_mass.hpp"

#include <stdexcept>

namespace wheelsoil {

SprungMass::SprungMass(double mass, double net_weight_at_start, Lift lift, double y0, double vy0,
                       const InstanceName& instance)
    : instance_(instance),
      mass_(mass),
      net_weight_at_start_(net_weight_at_start),
      law_(lift),
      lift_(lift.at_start),
      net_weight_(net_weight_at_start),
      y_(y0),
      vy_(vy0) {
  if (!(mass > 0.0)) throw std::invalid_argument("the sprung mass must be positive");
  if (lift.speed_squared && !(lift.start_speed > 0.0))
    throw std::invalid_argument("a lift that falls with the speed needs a positive horizontal speed at the start");
  kinetic_after_update_ = kinetic_energy();
}

void SprungMass::accept_strut_force(double strut_force, double v_before, double dt, double axle_vx) {
  // The constant law keeps the net weight of the start as it was computed (the same bits).
  if (law_.speed_squared) {
    lift_ = law_.at(axle_vx);
    net_weight_ = net_weight_at_start_ + law_.at_start - lift_;
  }
  ay_ = (net_weight_ - strut_force) / mass_;
  const double v1 = v_before + dt * ay_;
  external_work_ += dt * net_weight_ * 0.5 * (v_before + v1);
  kinetic_after_update_ = 0.5 * mass_ * v1 * v1;
  centred_vy_ = 0.5 * (v_before + v1);
}

void SprungMass::add_history(HistorySection section, HistoryRecord& r) const {
  if (section == HistorySection::state) {
    r.add("y_sprung", y_);
    r.add("vy_sprung", vy_);
    if (law_.speed_squared) r.add("lift", lift_);
  } else if (section == HistorySection::kinetic) {
    r.add("ke_sprung", kinetic_after_update_, ColumnRole::kinetic);
  }
}

void SprungMass::visit(Archive& a) {
  a.value("sprung.y", y_);
  a.value("sprung.vy", vy_);
  a.value("sprung.ay", ay_);
  a.value("sprung.external_work", external_work_);
  a.value("sprung.kinetic_after_update", kinetic_after_update_);
  a.value("sprung.centred_vy", centred_vy_);
}

}  // namespace wheelsoil
