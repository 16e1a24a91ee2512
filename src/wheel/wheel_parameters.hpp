#pragma once
// Parameters of the rigid wheel and of the wheel-soil interface (model.md 5, 8, 9). Defaults: the
// Boeing 367-80 main-gear tire of the reference landing (model.md 8).
#include <array>
#include <optional>
#include <string>

#include "parameters/choice_words.hpp"
#include "parameters/parameter_values.hpp"

namespace wheelsoil {

enum class WheelMotion {
  free,    // all three accelerations from the equations of motion (landing)
  towed,   // v_x prescribed constant; vertical motion and rotation free (towed soil-bin test)
  driven,  // v_x prescribed and omega prescribed to impose a slip ratio
  torque,  // torque prescribed, v_x free
  gear,    // the unsprung mass of a landing gear: strut force and the sprung mass's horizontal
           // inertia (docs/model.md 5.5)
};
// The words of wheel.motion ("free", "towed", "driven", "torque", "gear").
const ChoiceWords<WheelMotion>& wheel_motion_words();
inline const char* to_string(WheelMotion motion) { return wheel_motion_words().word(motion); }

struct WheelParameters {
  bool enabled = true;
  // The reference tire in SI as the unit parser reads scenarios/thesis/landing-soil-a.toml (model.md 8).
  double radius = 23.0 * 0.0254;  // r, m (23 in)
  double width = 0.4064;          // b, m (16 in)
  double mass = 10.0 * 0.45359237;  // m_w, kg (10 lb), whole tire
  std::optional<double> inertia;  // I, kg m^2, whole tire; solid disc m r^2 / 2 when absent
  std::array<double, 2> load{0.0, 9300.0 * 4.4482216152605};  // (P_x, P_y), N (9300 lbf)
  double torque = 0.0;                       // T, N m, whole tire (positive driving)
  double speed = 95.0 * 0.44704;             // touch-down speed, m/s (95 mph)
  double angle_deg = 13.9;                   // touch-down path angle below the horizontal, deg
  double omega = 0.0;  // initial angular velocity, rad/s (positive clockwise = rolling in +x)
  std::optional<int> touchdown_node;  // surface node i of first contact (of the refined grid)
  // or x of first contact, m: 3 ft, node 11 of the thesis's 45 x 10 grid of 12 ft (model.md 8)
  std::optional<double> touchdown_x = 3 * 0.3048;
  WheelMotion motion = WheelMotion::free;
  double slip = 0.0;  // imposed slip ratio for `driven`

  double moment_of_inertia() const { return inertia ? *inertia : 0.5 * mass * radius * radius; }
};

struct ContactParameters {
  std::string friction_law = "mohr-coulomb";  // a registered law (wheel/friction_law.hpp)
  ParameterValues friction_parameters;        // its [contact] keys, SI; absent: the law's defaults
  bool centripetal = true;  // include kappa_i = ((v_i - v_w).t_i)^2 / r (model.md 5.3)
  int max_iterations = 50;  // stick-slip iterations per step
};

}  // namespace wheelsoil
