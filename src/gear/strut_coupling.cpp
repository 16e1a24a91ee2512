#include "gear/strut_coupling.hpp"

#include <cmath>
#include <limits>

namespace wheelsoil {

StrutCoupling::StrutCoupling(RigidWheel& wheel, SprungMass& sprung, const StrutParameters& strut, double width)
    : wheel_(wheel), sprung_(sprung), strut_(strut), width_(width) {}

void StrutCoupling::bind(const DofLayout& layout) {
  wheel_block_ = layout.index(wheel_.name());
  sprung_block_ = layout.index(sprung_.name());
}

void StrutCoupling::couple(SoilModel&, double, double kick_dt, const std::vector<const double*>& v_before) {
  const StrutEnergies done = pending();  // the update since the previous evaluation
  energies_.air += done.air, energies_.stop += done.stop, energies_.orifice += done.orifice;
  force_ = strut_.force(stroke(), stroke_rate());
  const double per_width = force_.total() / width_;
  wheel_.set_axle_force(per_width);
  kick_dt_ = kick_dt;
  sprung_.accept_strut_force(per_width, v_before[sprung_block_][0], kick_dt, wheel_.vx());
}

StrutEnergies StrutCoupling::pending() const {
  // The strut's forces do the work -F s_dot_c kick on the two masses over an update (+F on the
  // wheel, -F on the sprung mass, each with its centred velocity): what the strut stores or
  // dissipates.
  const double k = (sprung_.centred_vy() - wheel_.centred_vy()) * kick_dt_ / width_;
  return {force_.air * k, force_.stop * k, force_.orifice * k};
}

StrutEnergies StrutCoupling::energies() const {
  const StrutEnergies p = pending();
  return {energies_.air + p.air, energies_.stop + p.stop, energies_.orifice + p.orifice};
}

double StrutCoupling::stable_time_step() const {
  const double mw = wheel_.mass(), ms = sprung_.mass();
  const double mu = mw * ms / (mw + ms) * width_;  // kg, whole strut
  const double k = strut_.stiffness(stroke()), c = strut_.damping(stroke_rate());
  double dt = 2.0 * std::sqrt(mu / k);
  if (c > 0.0) dt = std::min(dt, 2.0 * mu / c);
  return dt;
}

void StrutCoupling::add_history(HistorySection section, HistoryRecord& r) const {
  if (section == HistorySection::state) {
    r.add("strut_stroke", stroke());
    r.add("strut_velocity", stroke_rate());
    r.add("strut_force", force_.total());
  } else if (section == HistorySection::internal) {
    const StrutEnergies e = energies();
    r.add("energy_strut_air", e.air, ColumnRole::internal);
    r.add("energy_strut_stop", e.stop, ColumnRole::internal);
  } else if (section == HistorySection::losses) {
    r.add("energy_orifice", energies().orifice, ColumnRole::dissipated);
  }
}

void StrutCoupling::visit(Archive& a) {
  a.value("strut.force", force_);
  a.value("strut.kick_dt", kick_dt_);
  a.value("strut.energies", energies_);
}

}  // namespace wheelsoil
