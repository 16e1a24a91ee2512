#include "gear/landing_gear.hpp"

namespace wheelsoil {

const ChoiceWords<LiftLaw>& lift_law_words() {
  static const ChoiceWords<LiftLaw> words{{"constant", LiftLaw::constant}, {"speed-squared", LiftLaw::speed_squared}};
  return words;
}

// With lift L on the sprung mass the two fall together with a = ((m_s + m_w) g - L) / (m_s + m_w),
// so the strut holds the wheel with F = m_w (a - g) = -m_w L / (m_s + m_w) (tension), which the
// stop carries at the stroke s_0 = (F - A_a p_0) / k_e.
LandingGear attach_landing_gear(RigidWheel& wheel, const GearParameters& g, double wheel_mass, double gravity) {
  const double b = wheel.width();
  const double mw = wheel_mass, ms = g.sprung_mass, lift = g.lift_factor * ms * gravity;
  wheel.attach_gear(ms / b, g.horizontal_force / b, (ms + mw) * gravity / b);
  const double flight_force = -mw * lift / (ms + mw);
  const double s0 = (flight_force - g.strut.preload()) / g.strut.end_stop_stiffness;
  wheel.set_axle_force(flight_force / b);
  LandingGear gear;
  const SprungMass::Lift law{lift / b, g.lift_law == LiftLaw::speed_squared, wheel.vx()};
  gear.sprung =
      std::make_unique<SprungMass>(ms / b, (ms * gravity - lift) / b, law, wheel.y() + s0, wheel.vy(), wheel.instance());
  gear.strut = std::make_unique<StrutCoupling>(wheel, *gear.sprung, g.strut, b);
  return gear;
}

}  // namespace wheelsoil
