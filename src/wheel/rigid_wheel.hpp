#pragma once
// The rigid wheel as a body (docs/model.md 5.1): centre (x_w, y_w) and rotation theta, their
// velocities and accelerations (one DofBlock "wheel" of three), mass and moment of inertia, the
// motion mode, and the external loads: axle load P, weight W, torque T. Quantities per unit width
// (the tire's divided by its width b). Its accelerations are set by the wheel-soil contact, which
// solves the wheel's equations of motion with the contact forces.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "solver/body.hpp"
#include "solver/instance_name.hpp"
#include "wheel/contact_body.hpp"
#include "wheel/circle_surface.hpp"
#include "wheel/contact_system.hpp"
#include "mesh/surface_profile.hpp"
#include "wheel/wheel_parameters.hpp"

namespace wheelsoil {

class RigidWheel final : public Body, public ContactBody {
 public:
  // Places the wheel with its lowest point on the surface at the touch-down point, with the
  // touch-down velocity (docs/model.md 8). Throws std::invalid_argument when it would start
  // inside the soil or the touch-down point is not on the surface.
  // `instance`: its name among several wheels (none: the one wheel, named "wheel").
  RigidWheel(const WheelParameters& wheel, double gravity, const SurfaceProfile& surface,
             const InstanceName& instance = {});
  RigidWheel(const RigidWheel&) = delete;  // its surface refers to its own state
  RigidWheel& operator=(const RigidWheel&) = delete;

  std::string name() const override { return instance_.named() ? instance_.name() : "wheel"; }
  const char* history_prefix() const override { return instance_.column_prefix(); }
  const InstanceName& instance() const override { return instance_; }
  std::vector<DofBlock> dof_blocks() override;
  double kinetic_energy() const override;
  double external_work() const override { return external_work_ + constraint_work_; }
  void add_history(HistorySection section, HistoryRecord& record) const override;
  void visit(Archive& archive) override;

  // The contact's view (wheel/contact_body.hpp).
  const BodySurface& surface() const override { return surface_; }
  std::array<double, 2> x_extent() const override { return {x() - radius(), x() + radius()}; }
  double tangential_surface_speed(const double* v) const override { return radius() * v[2]; }
  double tangential_lever_arm() const override { return radius(); }
  // P_y, or in gear mode the soil's vertical force on the wheel (0 in flight).
  double drag_ratio_load(double vertical_force, bool in_contact) const override {
    return motion_ == WheelMotion::gear ? (in_contact ? vertical_force : 0.0) : load_y_per_width();
  }
  // Centre position, rotation, velocities, accelerations (evaluation values).
  double x() const { return d_[0]; }
  double y() const { return d_[1]; }
  double theta() const { return d_[2]; }
  double vx() const { return v_[0]; }
  double vy() const { return v_[1]; }
  double omega() const { return v_[2]; }
  double ax() const { return a_[0]; }
  double ay() const { return a_[1]; }
  double alpha() const { return a_[2]; }
  double radius() const { return surface_.radius(); }
  double width() const override { return width_; }
  double mass() const override { return mass_; }  // per unit width, kg/m
  // Mass of the horizontal motion per unit width: the wheel's, plus the sprung mass in gear mode.
  double horizontal_mass() const override { return mass_x_; }
  WheelMotion motion() const { return motion_; }
  // v_x is prescribed (towed, driven): along x the wheel behaves as infinitely heavy.
  bool x_prescribed() const override { return motion_ == WheelMotion::towed || motion_ == WheelMotion::driven; }
  double load_x_per_width() const override { return load_[0]; }
  double load_y_per_width() const { return load_[1]; }
  // The load the contact force ratios refer to: P_y, or in gear mode the weight of the gear's
  // share of the aircraft (sprung and wheel), per unit width.
  double reference_load_per_width() const override { return reference_load_; }

  // Gear mode (docs/model.md 5.5): the sprung mass moves with the axle horizontally and the
  // horizontal force acts on it, both per unit width; reference_load: see above.
  void attach_gear(double sprung_mass, double horizontal_force, double reference_load);
  // The strut's force on the axle, per unit width, + down (into the soil); set by the strut
  // coupling at every evaluation. Not booked as external work: the strut books its energies.
  void set_axle_force(double force) { axle_force_ = force; }
  double axle_force() const { return axle_force_; }
  // (r omega - v_x) / max(|v_x|, |r omega|): the driving slip (r omega - v_x) / (r omega) of a
  // driven wheel, minus the skid (v_x - r omega) / v_x of a braked or spinning-up one; -1 for a
  // wheel that slides without turning, 0 at rest.
  double slip() const override;

  // The equations of motion for the coming velocity update v' = v_before + kick_dt a, with the
  // prescribed accelerations of the motion mode (docs/model.md 5.3).
  WheelEquation equation(const double* v_before, double kick_dt, double friction) const override;
  // Sets the accelerations, and books the work of the external loads and of the constraint
  // reactions over the update that follows, and the kinetic energy after it.
  void accept_accelerations(const std::array<double, 3>& a, const std::array<double, 3>& constraint,
                            const double* v_before, double kick_dt) override;
  // Work of a reaction of prescribed motion outside the update (a normal impulse's x part).
  void book_constraint_work(double work) override { constraint_work_ += work; }
  double constraint_work() const { return constraint_work_; }
  // J/m, with the velocities of the update that follows the last accepted accelerations.
  double kinetic_energy_after_update() const { return kinetic_after_update_; }
  // The velocity at the centre of the update that follows the last accepted accelerations,
  // v_before + (kick/2) a: the one every force's work over that update is booked with.
  double centred_vy() const { return centred_vy_; }

 private:
  InstanceName instance_;
  WheelMotion motion_;
  double width_, mass_, inertia_;
  std::array<double, 2> load_;  // P per unit width
  double torque_, weight_;      // T and m_w g per unit width
  double mass_x_;               // horizontal mass per unit width
  double reference_load_;
  double axle_force_ = 0.0;     // strut force on the axle (gear mode)
  double target_omega_ = 0.0;   // driven mode
  std::array<double, 3> d_{}, v_{}, a_{};
  CircleSurface surface_;
  double external_work_ = 0.0;    // axle load, weight and torque, J/m
  double constraint_work_ = 0.0;  // reactions of prescribed motion, J/m
  double kinetic_after_update_ = 0.0;
  double centred_vy_ = 0.0;
};

}  // namespace wheelsoil
