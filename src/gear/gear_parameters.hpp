#pragma once
// Parameters of the landing gear of `wheel.motion = "gear"` (docs/model.md 5.5, docs/scenario.md
// [gear]): one tire's share of the aircraft's mass, joined to the wheel by an oleo-pneumatic
// strut (Milwitzky and Cook, NACA Report 1154). SI, whole tire (not per unit width).
#include <optional>

#include "parameters/choice_words.hpp"

namespace wheelsoil {

// How the wing lift on the sprung mass follows the aircraft's speed (docs/model.md 5.5):
//   constant:      L = K_L m_s g (a touch-down and the first metres of a roll);
//   speed_squared: L = K_L m_s g (v_x / v_x0)^2, v_x the axle's horizontal speed and v_x0 its
//                  speed at the start (the lift of a wing at a constant angle of attack, which
//                  falls as the aircraft slows: a ground roll).
enum class LiftLaw { constant, speed_squared };
// The words of gear.lift_law ("constant", "speed-squared").
const ChoiceWords<LiftLaw>& lift_law_words();

struct StrutParameters {
  double stroke = 0.0;               // usable stroke, m
  double piston_area = 0.0;          // A_a, m^2 (pneumatic area)
  double air_pressure = 0.0;         // p_0, Pa gauge, fully extended
  double air_volume = 0.0;           // V_0, m^3, fully extended
  double polytropic_exponent = 1.1;  // n
  double orifice_area = 0.0;         // A_n, m^2
  double discharge_coefficient = 0.7;  // C_d
  double oil_density = 870.0;          // rho_o, kg/m^3
  std::optional<double> hydraulic_area;  // A_h, m^2; A_a when absent
  double end_stop_stiffness = 1e8;       // N/m, top-out and bottoming stops

  double oil_area() const { return hydraulic_area ? *hydraulic_area : piston_area; }
  double preload() const { return piston_area * air_pressure; }  // A_a p_0, N
};

struct GearParameters {
  double sprung_mass = 0.0;       // kg, the share of the aircraft's mass on this tire
  double lift_factor = 1.0;       // K_L: wing lift / weight of that share at the start speed
  LiftLaw lift_law = LiftLaw::constant;
  double horizontal_force = 0.0;  // N, thrust minus aerodynamic drag on the share, + forward
  StrutParameters strut;
};

}  // namespace wheelsoil
