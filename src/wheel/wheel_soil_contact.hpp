#pragma once
// The rigid wheel coupled to the soil through the stick-slip Mohr-Coulomb interface (SPEC 5).
//
// Each evaluation (couple()):
//   1. contact detection: a surface node inside the wheel enters contact and is placed on the
//      circle along n_i; nodes already in contact are projected back onto the circle (5.2);
//   2. the interface equations of every contact node with the velocity-level terms, the
//      centripetal term (switch), the 3 x 3 wheel system (wheel/contact_system.hpp);
//   3. stick-slip iteration from "all stick": stick nodes above the Coulomb limit slip, slip nodes
//      whose slip would reverse stick, nodes that would need a tensile force separate; re-solved
//      until the sets stop changing (bounded, counted when exceeded) (5.3);
//   4. the forces p_i are added to the soil nodes, the wheel accelerations are set, and the
//      derived quantities of SPEC 5.1 and 12 are evaluated.
// Wheel quantities are per unit width (the tire's divided by its width b).
#include <array>
#include <cstdint>
#include <vector>

#include "solver/soil_system.hpp"
#include "solver/state_archive.hpp"
#include "wheel/contact_system.hpp"
#include "wheel/wheel_parameters.hpp"

namespace wheelsoil {

struct ContactNodeReport {
  int i;                 // surface node index (j = 0)
  double x, y;           // position, m
  double angle_deg;      // theta = atan2(n_y, n_x) (90 deg below the centre, < 90 ahead)
  double normal_force;   // p_i.n_i on the soil node, N per unit width (positive pushes into soil)
  double tangential_force;  // p_i.t_i, N per unit width
  ContactState state;
};

// Everything the history and the summary report about the wheel at the evaluation time.
struct WheelObservables {
  double drag = 0.0;                // D = x-resultant of the soil on the wheel, + opposite to travel, N/m
  double thrust = 0.0;              // H, N/m
  double rolling_resistance = 0.0;  // R, N/m
  double sinkage = 0.0;             // depth of the lowest point below the undisturbed surface, m
  int n_contact = 0, n_stick = 0, n_slip = 0;
  int first_node = -1, last_node = -1;       // surface node indices (rear-most and front-most)
  double first_angle = 0.0, last_angle = 0.0;  // deg
  std::array<double, 3> constraint{0.0, 0.0, 0.0};  // reaction of prescribed motion: F_x, F_y (N/m), T (N)
  int stick_slip_iterations = 0;
  bool stick_slip_settled = true;
  double max_projection = 0.0;      // largest radial correction of a contact node this step, m
};

struct WheelEnergies {
  double friction = 0.0;          // dissipated by slip along the interface, J/m
  double impact = 0.0;            // dissipated along the normal (first-contact impulses), J/m
  double constraint_work = 0.0;   // work of the reactions of prescribed motion, J/m
  double projection = 0.0;        // work of placing contact nodes on the circle against the soil forces, J/m
  double external_work = 0.0;     // work of the axle load, weight and torque, J/m
};

class WheelSoilContact final : public SoilCoupling {
 public:
  // Places the wheel with its lowest point on the surface at the touch-down point, with the
  // touch-down velocity (SPEC 8). Throws std::invalid_argument when it would start inside the soil.
  WheelSoilContact(const WheelParameters& wheel, const ContactParameters& contact, const SoilModel& soil);

  std::vector<DofBlock> dof_blocks() override;
  void couple(SoilModel& soil, double t, double kick_dt, const std::vector<const double*>& v_before) override;
  void after_velocity_update(SoilModel& soil, const std::vector<double*>& v) override;

  // Wheel state per unit width: centre position, rotation, velocities, accelerations.
  double x() const { return d_[0]; }
  double y() const { return d_[1]; }
  double theta() const { return d_[2]; }
  double vx() const { return v_[0]; }
  double vy() const { return v_[1]; }
  double omega() const { return v_[2]; }
  double ax() const { return a_[0]; }
  double ay() const { return a_[1]; }
  double alpha() const { return a_[2]; }
  double radius() const { return radius_; }
  double width() const { return width_; }
  double load_x_per_width() const { return load_[0]; }
  double load_y_per_width() const { return load_[1]; }
  double kinetic_energy() const;       // J/m, with the evaluation velocities
  // J/m, with the velocities of the update that follows the last coupling (see SoilModel).
  double kinetic_energy_after_update() const { return kinetic_after_update_; }
  double external_work() const;        // axle load, torque and weight, J/m, booked per update
  double slip() const;                 // (r omega - v_x) / (r omega); NaN when omega = 0
  const WheelObservables& observables() const { return obs_; }
  const WheelEnergies& energies() const { return energies_; }
  const std::vector<ContactNodeReport>& contact_nodes() const { return report_; }
  std::uint64_t unsettled_steps() const { return unsettled_steps_; }

  void save(ArchiveWriter& a) const;
  void load(ArchiveReader& a);

  // Test access: the contact flags of the surface nodes and the last system solved.
  bool in_contact(int i) const { return in_contact_[std::size_t(i)] != 0; }

 private:
  void detect_and_project(SoilModel& soil, const std::vector<const double*>& v_before, double dt);
  double surface_y0(double x) const;

  WheelMotion motion_;
  ContactParameters contact_;
  double radius_, width_, mass_, inertia_;
  std::array<double, 2> load_;  // P per unit width
  double torque_, weight_;      // T and m_w g per unit width
  double target_omega_ = 0.0;   // driven mode
  std::array<double, 3> d_{}, v_{}, a_{};
  std::vector<double> surface_x0_, surface_y0_;  // initial surface profile
  std::vector<std::uint8_t> in_contact_, newly_in_contact_;
  std::vector<int> contact_list_;                 // surface indices i in contact, ascending
  std::vector<double> gap_;                       // distance outside the circle (speculative contact), m
  std::vector<double> normal_target_;             // normal relative velocity set by the contact forces, m/s
  std::vector<ContactNodeEquation> equations_;
  std::vector<double> strength_;                  // slip strength per contact length (C_a, rate term), Pa
  std::vector<ContactState> previous_state_;
  ContactSolution solution_;
  std::vector<ContactNodeReport> report_;
  WheelObservables obs_;
  WheelEnergies energies_;
  std::uint64_t unsettled_steps_ = 0;
  double kinetic_after_update_ = 0.0;
  int imax_;
};

}  // namespace wheelsoil
