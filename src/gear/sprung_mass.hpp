#pragma once
// The sprung mass of the landing gear (docs/model.md 5.5): one tire's share of the aircraft, a
// body with one degree of freedom, its vertical position y_s (block "sprung"; y down). It moves
// horizontally with the axle, so its horizontal inertia is carried by the wheel's x equation
// (RigidWheel, gear mode). It feels its weight minus the wing lift, and the strut force; its
// acceleration is set by the strut coupling. Per unit width of the tire, like the wheel.
#include <array>
#include <string>
#include <vector>

#include "solver/body.hpp"
#include "solver/instance_name.hpp"

namespace wheelsoil {

class SprungMass final : public Body {
 public:
  // mass and net weight (weight minus lift) per unit width; starts at y0 with velocity vy0.
  // `instance`: the wheel's whose gear it is (none: the one wheel's, named "sprung").
  SprungMass(double mass_per_width, double net_weight_per_width, double y0, double vy0,
             const InstanceName& instance = {});

  std::string name() const override { return instance_.qualify("sprung"); }
  const char* history_prefix() const override { return instance_.column_prefix(); }
  std::vector<DofBlock> dof_blocks() override { return {{name(), &y_, &vy_, &ay_, 1}}; }
  double kinetic_energy() const override { return 0.5 * mass_ * vy_ * vy_; }
  double external_work() const override { return external_work_; }
  void add_history(HistorySection section, HistoryRecord& record) const override;
  void visit(Archive& archive) override;

  double mass() const { return mass_; }
  double net_weight() const { return net_weight_; }
  double y() const { return y_; }
  double vy() const { return vy_; }
  double ay() const { return ay_; }
  // Sets the acceleration for the coming update v' = v_before + kick_dt a under the applied
  // force `strut_force` (pushing it up, -y), and books the work of the net weight over the update
  // and the kinetic energy after it (the discrete form of SoilModel::accelerations_from_forces).
  void accept_strut_force(double strut_force, double v_before, double kick_dt);
  // The velocity at the centre of that update, v_before + (kick/2) a.
  double centred_vy() const { return centred_vy_; }

 private:
  InstanceName instance_;
  double mass_, net_weight_;
  double y_, vy_, ay_ = 0.0;
  double external_work_ = 0.0;  // of the net weight, J/m
  double kinetic_after_update_ = 0.0;
  double centred_vy_ = 0.0;
};

}  // namespace wheelsoil
