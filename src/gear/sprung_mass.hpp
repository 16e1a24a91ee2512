#pragma once
// The sprung mass of the landing gear (docs/model.md 5.5): one tire's share of the aircraft, a
// body with one degree of freedom, its vertical position y_s (block "sprung"; y down). It moves
// horizontally with the axle, so its horizontal inertia is carried by the wheel's x equation
// (RigidWheel, gear mode). It feels its weight minus the wing lift, and the strut force; its
// acceleration is set by the strut coupling. Per unit width of the tire, like the wheel. The lift
// is constant, or falls with the square of the axle's horizontal speed (gear.lift_law, model.md
// 5.5).
#include <array>
#include <string>
#include <vector>

#include "solver/body.hpp"
#include "solver/instance_name.hpp"

namespace wheelsoil {

class SprungMass final : public Body {
 public:
  // The wing lift per unit width: `at_start` at the speed `start_speed`; with `speed_squared`
  // at_start (v_x / start_speed)^2, else at_start.
  struct Lift {
    double at_start = 0.0;
    bool speed_squared = false;
    double start_speed = 0.0;
    double at(double vx) const {
      return speed_squared ? at_start * (vx / start_speed) * (vx / start_speed) : at_start;
    }
  };
  // mass, and weight minus the lift at the start, per unit width, and the lift; starts at y0 with
  // velocity vy0. `instance`: the wheel's whose gear it is (none: the one wheel's, named
  // "sprung").
  SprungMass(double mass_per_width, double net_weight_at_start, Lift lift, double y0, double vy0,
             const InstanceName& instance = {});

  std::string name() const override { return instance_.qualify("sprung"); }
  const char* history_prefix() const override { return instance_.column_prefix(); }
  std::vector<DofBlock> dof_blocks() override { return {{name(), &y_, &vy_, &ay_, 1}}; }
  double kinetic_energy() const override { return 0.5 * mass_ * vy_ * vy_; }
  double external_work() const override { return external_work_; }
  void add_history(HistorySection section, HistoryRecord& record) const override;
  void visit(Archive& archive) override;

  double mass() const { return mass_; }
  // Weight minus the lift of the last update, per unit width.
  double net_weight() const { return net_weight_; }
  double lift() const { return lift_; }
  double y() const { return y_; }
  double vy() const { return vy_; }
  double ay() const { return ay_; }
  // Sets the acceleration for the coming update v' = v_before + kick_dt a under the applied
  // force `strut_force` (pushing it up, -y) and the lift at the axle's horizontal speed
  // `axle_vx`, and books the work of the net weight over the update and the kinetic energy after
  // it (the discrete form of SoilModel::accelerations_from_forces).
  void accept_strut_force(double strut_force, double v_before, double kick_dt, double axle_vx);
  // The velocity at the centre of that update, v_before + (kick/2) a.
  double centred_vy() const { return centred_vy_; }

 private:
  InstanceName instance_;
  double mass_, net_weight_at_start_;
  Lift law_;
  double lift_, net_weight_;  // of the last update
  double y_, vy_, ay_ = 0.0;
  double external_work_ = 0.0;  // of the net weight, J/m
  double kinetic_after_update_ = 0.0;
  double centred_vy_ = 0.0;
};

}  // namespace wheelsoil
