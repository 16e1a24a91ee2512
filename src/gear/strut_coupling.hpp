#pragma once
// The oleo-pneumatic strut between the wheel and the sprung mass (docs/model.md 5.5), a coupling of
// the soil system added before the wheel-soil contact. Each evaluation (couple()) it evaluates the
// strut law at the stroke s = y_s - y_w and its rate (the evaluation state of both bodies), gives
// the force to the wheel as an applied vertical load (pushing it down) and sets the sprung mass's
// acceleration (pushing it up). Its energies are the work of its force with the centred stroke rate
// of each update, s_dot_c = v_s,c - v_w,c (the velocities at the centre of the update, which the
// bodies know once their accelerations are set: the wheel's after the contact): the air spring's
// and the stops' (stored) and the orifice's (dissipated), so that the energy balance closes. Like
// every energy of the history (docs/model.md 2.8) they include the update that follows the row.
#include <string>
#include <vector>

#include "gear/oleo_strut.hpp"
#include "gear/sprung_mass.hpp"
#include "solver/coupling.hpp"
#include "wheel/rigid_wheel.hpp"

namespace wheelsoil {

struct StrutEnergies {
  double air = 0.0, stop = 0.0, orifice = 0.0;  // J per unit width
};

class StrutCoupling final : public Coupling {
 public:
  // `width`: the tire width b (the strut's forces are per unit width of it, like the wheel's).
  StrutCoupling(RigidWheel& wheel, SprungMass& sprung, const StrutParameters& strut, double width);

  std::string name() const override { return wheel_.instance().qualify("strut"); }
  // The wheel's prefix: its gear's columns carry its name.
  const char* history_prefix() const override { return wheel_.history_prefix(); }
  void bind(const DofLayout& layout) override;
  void couple(SoilModel& soil, double t, double kick_dt, const std::vector<const double*>& v_before) override;
  // The explicit limits of the two-mass oscillator: 2 sqrt(mu / k) for the spring (air or stop)
  // and 2 mu / c for the orifice, mu the reduced mass.
  double stable_time_step() const override;
  void add_history(HistorySection section, HistoryRecord& record) const override;
  void visit(Archive& archive) override;

  double stroke() const { return sprung_.y() - wheel_.y(); }
  double stroke_rate() const { return sprung_.vy() - wheel_.vy(); }
  // The strut force of the last evaluation, N (whole strut, not per unit width).
  double force() const { return force_.total(); }
  // Including the update that follows the last evaluation.
  StrutEnergies energies() const;
  const OleoStrut& strut() const { return strut_; }

 private:
  RigidWheel& wheel_;
  SprungMass& sprung_;
  OleoStrut strut_;
  double width_;
  std::size_t wheel_block_ = 0, sprung_block_ = 0;
  StrutForce force_;     // of the last evaluation, N
  double kick_dt_ = 0.0;  // of the update that follows it (0 before the first evaluation)
  StrutEnergies energies_;  // up to the update before it
  // The energies of the update that follows the last evaluation.
  StrutEnergies pending() const;
};

}  // namespace wheelsoil
