#pragma once
// The contact interface between a body (a ContactBody: the rigid wheel's rim) and the soil
// surface, with the stick-slip interface of docs/model.md 5.2-5.3. A Coupling of the soil system;
// it holds only the surface nodes it couples, so that several contacts share one soil (5.6).
//
// Each evaluation (couple()):
//   1. contact detection: a surface node inside the body enters contact and is placed on its
//      surface along the normal; nodes already in contact are projected back onto it; a surface
//      edge neither of whose nodes is in contact, whose interior reaches into the body, is held
//      at its point deepest in it (an edge point, shared by its two nodes) (5.2);
//   2. the interface equations of every contact node with the velocity-level terms, the
//      centripetal term (switch), the 3 x 3 wheel system (wheel/contact_system.hpp);
//   3. stick-slip iteration from "all stick": stick nodes above the slip limit of the friction law
//      slip, slip nodes whose slip would reverse stick, nodes that would need a tensile force
//      separate; re-solved until the sets stop changing (bounded, counted when exceeded) (5.3);
//   4. the forces p_i are added to the soil nodes, the wheel's accelerations are set, and the
//      derived quantities of docs/model.md 5.1 and 12 are evaluated.
// After the velocity update (after_velocity_update), normal impulses restore the contact
// constraint that the hour-glass correction disturbed.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "solver/coupling.hpp"
#include "mesh/surface_profile.hpp"
#include "wheel/contact_body.hpp"
#include "wheel/contact_system.hpp"
#include "wheel/friction_law.hpp"
#include "wheel/wheel_parameters.hpp"

namespace wheelsoil {

struct ContactNodeReport {
  int i;                 // surface node index (j = 0); of an edge point, its rear node
  double edge;           // 0 for a node; for an edge point, its place xi in (0, 1) from node i to i + 1
  double x, y;           // position, m
  double angle_deg;      // theta = atan2(n_y, n_x) (90 deg below the centre, < 90 ahead)
  double normal_force;   // p_i.n_i on the soil node, N per unit width (positive pushes into soil)
  double tangential_force;  // p_i.t_i, N per unit width
  ContactState state;
};

// What the history and the summary report about the contact at the evaluation time.
struct ContactObservables {
  double drag = 0.0;                // D = x-resultant of the soil on the wheel, + opposite to travel, N/m
  double vertical_force = 0.0;      // y-resultant of the soil on the wheel, + up (carrying it), N/m
  // The part of it the hour-glass forces at the contact nodes hold (-sum f_hg,y, model.md 2.7.2), N/m.
  double hourglass_vertical_force = 0.0;
  double thrust = 0.0;              // H, N/m
  double rolling_resistance = 0.0;  // R, N/m
  // The soil's torque on the wheel about its axle, positive in the sense of omega (rolling in +x):
  // -r times the sum of the tangential contact forces on the soil, N m per m of width.
  double torque = 0.0;
  double sinkage = 0.0;             // depth of the lowest point below the undisturbed surface, m
  int n_contact = 0, n_stick = 0, n_slip = 0;
  int first_node = -1, last_node = -1;       // surface node indices (rear-most and front-most)
  double first_angle = 0.0, last_angle = 0.0;  // deg
  std::array<double, 3> constraint{0.0, 0.0, 0.0};  // reaction of prescribed motion: F_x, F_y (N/m), T (N)
  int stick_slip_iterations = 0;
  bool stick_slip_settled = true;
  double max_projection = 0.0;      // largest correction of a contact node onto the surface this step, m
  // How far a surface edge reaches into the body between its nodes, beyond the chord's own depth
  // l^2/(8 r) where both its nodes are in contact (model.md 5.2): an edge with a node in contact
  // is left to its nodes, so a long one can pass into the rim, m.
  double edge_penetration = 0.0;
};

struct ContactEnergies {
  double friction = 0.0;    // dissipated by slip along the interface, J/m
  double impact = 0.0;      // dissipated along the normal (first-contact impulses), J/m
  double projection = 0.0;  // work of placing contact nodes on the surface against the soil forces, J/m
};

class SoilContactInterface final : public Coupling {
 public:
  // `surface`: the undisturbed soil surface of `soil`'s mesh (the one the wheel was placed on).
  // `body`: the body it holds (the rigid wheel), which outlives it.
  // `surface`: the soil's surface nodes (the window's); `undisturbed`: the surface the sinkage is
  // measured from, when it reaches beyond the window (a domain that follows the wheel, model.md
  // 2.11), else `surface`.
  SoilContactInterface(ContactBody& body, const ContactParameters& contact, const SurfaceProfile& surface,
                       const SurfaceProfile* undisturbed = nullptr);

  // A point of the soil surface that the body holds: a surface node (xi = 0, all of it on node
  // n1), or the point of an edge's interior deepest in the body (xi in (0, 1): 1 - xi of the
  // point on n1, xi on n2). 8-byte members only: it is written to checkpoints byte for byte.
  struct ContactPoint {
    std::int64_t i;  // surface index of n1
    double xi;
    double gap;      // distance outside the body (speculative contact), m
    std::size_t n1, n2;
    bool on_edge() const { return xi != 0.0; }
  };

  std::string name() const override { return body_.instance().qualify("wheel-soil contact"); }
  // The wheel's prefix: its contact's columns carry its name.
  const char* history_prefix() const override { return body_.instance().column_prefix(); }
  void bind(const DofLayout& layout) override;
  void couple(SoilModel& soil, double t, double kick_dt, const std::vector<const double*>& v_before) override;
  void after_velocity_update(SoilModel& soil, const std::vector<double*>& v) override;
  void add_history(HistorySection section, HistoryRecord& record) const override;
  void visit(Archive& archive) override;
  // The soil's window shifted by one column (SoilModel::shift_window, model.md 2.11): every
  // per-node state moves with its node; the entering surface node is out of contact.
  void shift_window();

  const ContactBody& body() const { return body_; }
  const FrictionLaw& friction_law() const { return *law_; }
  const ContactObservables& observables() const { return obs_; }
  const ContactEnergies& energies() const { return energies_; }
  const std::vector<ContactNodeReport>& contact_nodes() const { return report_; }
  std::uint64_t unsettled_steps() const { return unsettled_steps_; }
  // Evaluations times nodes at which a node this contact holds was held by another contact too
  // (model.md 5.6: wheels whose patches meet are outside the model).
  std::uint64_t shared_nodes() const { return shared_nodes_; }
  bool in_contact(int i) const { return in_contact_[std::size_t(i)] != 0; }
  // Whether the surface edge (i, i + 1) is held by the body at an edge point.
  bool edge_held(int i) const { return edge_in_contact_[std::size_t(i)] != 0; }

 private:
  // Velocities before the coming update, by block.
  struct Velocities {
    const double* soil_x;
    const double* soil_y;
    const double* wheel;
  };
  Velocities velocities(const std::vector<const double*>& v_before) const;
  // The point's mass, force, velocity and position as one body: for an edge point the effective
  // mass 1 / ((1 - xi)^2 / m1 + xi^2 / m2) of a force split (1 - xi, xi) between its nodes, the
  // force that gives it the acceleration (1 - xi) f1 / m1 + xi f2 / m2 (model.md 5.2).
  struct PointState {
    double mass, fx, fy, vx, vy, x, y;
  };
  PointState point_state(const SoilModel& soil, const ContactPoint& p, const double* vx, const double* vy) const;
  void detect_and_project(SoilModel& soil, const Velocities& v, double dt);
  void detect_edges(SoilModel& soil, const Velocities& v, double dt);
  double contact_length(const SoilModel& soil, const ContactPoint& p) const;
  void build_equations(const SoilModel& soil, const Velocities& v, double dt);
  void settle_stick_slip(const SoilModel& soil, const WheelEquation& weq, const Velocities& v, double dt);
  bool separate_tensile_nodes(const SoilModel& soil);
  bool update_stick_slip_states(const SoilModel& soil, const Velocities& v, double dt);
  void apply_contact_forces(SoilModel& soil, const Velocities& v, double dt);
  void update_contact_range();
  // Marks the soil nodes of the points in contact as coupled (SoilModel::coupled_nodes), and
  // unmarks those this contact marked before: each contact owns only its nodes.
  void mark_coupled_nodes(SoilModel& soil);
  void find_couplings(const SoilModel& soil);
  // sum over the points j coupled to k of W_kj p_j: what the other points' forces add to point k's
  // acceleration (0 without couplings), m/s^2.
  std::array<double, 2> coupled_acceleration(std::size_t k) const;
  void coupled_normal_impulses(bool x_prescribed);
  void measure_edge_penetration(const SoilModel& soil);

  ContactBody& body_;
  std::unique_ptr<FrictionLaw> law_;
  bool centripetal_;
  int max_iterations_;
  SurfaceProfile surface_;  // the undisturbed soil surface
  int imax_;                // last surface node index
  std::size_t soil_x_ = 0, soil_y_ = 1, wheel_block_ = 2;  // DofBlock positions (bind)
  std::vector<std::uint8_t> in_contact_;          // per surface node
  std::vector<std::uint8_t> edge_in_contact_;     // per surface edge (i, i + 1): held at an edge point
  std::vector<double> edge_allowed_depth_;        // how deep a held edge may stay inside the body, m
  std::vector<ContactPoint> points_;              // in contact, ascending along the surface
  std::vector<std::size_t> coupled_;              // soil nodes this contact marked coupled, ascending
  std::vector<double> normal_target_;             // normal relative velocity set by the contact forces, m/s
  std::vector<double> normal_excess_;             // scratch of after_velocity_update: u_i - u*_i, then J_i
  std::vector<ContactNodeEquation> equations_;
  std::vector<ContactCoupling> couplings_;        // of edge points that share a node
  std::vector<double> strength_;                  // slip strength per contact length of the law, Pa
  ContactSolution solution_;
  std::vector<ContactNodeReport> report_;
  ContactObservables obs_;
  ContactEnergies energies_;
  std::uint64_t unsettled_steps_ = 0;
  std::uint64_t shared_nodes_ = 0;
};

}  // namespace wheelsoil
