#pragma once
// The soil as a discrete dynamical system: nodal state, element state, and the evaluation of
// nodal forces and accelerations (model.md 2-4). Time integration is separate
// (solver/integrator.hpp): the integrators move displacements and velocities; this class turns them
// into accelerations and a stable time step.
//
// One evaluation (evaluate_forces, then accelerations_from_forces):
//   1. element pass over chunks of a grid row (threads, each a band of whole rows;
//      element_kernels.hpp): for the central difference first the drift of the node rows it
//      reads (SoilDrift), then current geometry, density (2.24), strain (small-strain or
//      updated-Lagrangian), stress through the constitutive model, element nodal forces
//      (3.80)-(3.87), stable time step (3.32)-(3.44); after each row of elements, the gather of
//      the interior nodes above it (step 3) from a two-row buffer in the cache; for the central
//      difference (a drift) of an undamped soil, their accelerations (step 5) as well, and the
//      coefficients of their work terms (the terms need the kick, known once every element's
//      stable step is: node_kernels.hpp, NodeWorkCoefficients);
//   2. boundary edges: transmitting tractions (4.4) and the surface load (4.2);
//   3. node pass (one thread) for the nodes step 1 did not gather (the sides of the grid and the
//      rows between the bands): gather of element forces (race-free: every node reads its <= 4
//      elements in a fixed order, the same result for any thread count), gravity,
//      mass-proportional damping, residual force (3.18), boundary forces, internal work;
//   4. (a coupling such as the wheel may add forces to the nodes of the grid's sides here: the
//      contact acts on the surface row);
//   5. accelerations a = F/m, zero for prescribed components (and for the central difference the
//      kick of the half-step velocities in the same pass; of the interior nodes accelerated in
//      step 1, the kick alone, and their work terms from the coefficients).
// The passes run on the model's ThreadTeam (solver/thread_team.hpp), of omp_get_max_threads()
// threads. No heap allocation happens after construction (but once, should an evaluation run on
// another thread count than omp_get_max_threads() gave at construction: the team starts its
// threads again and the row buffers grow).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "boundary/boundary_conditions.hpp"
#include "boundary/firm_base.hpp"
#include "material/constitutive_model.hpp"
#include "mesh/structured_mesh.hpp"
#include "parameters/choice_words.hpp"
#include "solver/ale_mesh_motion.hpp"
#include "solver/element_geometry.hpp"
#include "solver/element_kernels.hpp"
#include "solver/node_kernels.hpp"
#include "solver/row_balance.hpp"
#include "solver/state_archive.hpp"
#include "solver/swept_remap.hpp"
#include "solver/thread_team.hpp"

namespace wheelsoil {

enum class Kinematics { small_strain, updated_lagrangian };
// The words of solver.kinematics ("small-strain", "updated-lagrangian").
const ChoiceWords<Kinematics>& kinematics_words();

// The central difference's drift of the soil's nodes, made by the element pass:
// u += dt v_half, v = v_half + (dt/2) a (3.25) (solver/dof_updates.hpp).
struct SoilDrift {
  const double *v_half_x = nullptr, *v_half_y = nullptr;
  double dt = 0.0;
};
// Hour-glass control (model.md 2.7): the source's velocity correction (Last and Harkness), the
// stiffness and the viscous forms of Flanagan and Belytschko (1981), the assumed-strain
// stiffness (2.7.3), or none.
enum class HourglassControl {
  last_harkness,
  flanagan_belytschko,
  flanagan_belytschko_viscous,
  assumed_strain,
  none
};
// Default solver.hourglass_strength of each control: the source's full correction, kappa = 1;
// s = 0.1 for the Flanagan-Belytschko forms (their typical range is 0.03-0.15); the physical
// bending stiffness, 1, for the assumed-strain form.
inline double default_hourglass_strength(HourglassControl c) {
  return c == HourglassControl::last_harkness || c == HourglassControl::assumed_strain ? 1.0 : 0.1;
}
// The words of solver.hourglass ("flanagan-belytschko", ...).
const ChoiceWords<HourglassControl>& hourglass_words();
enum class InitialStress { geostatic, none };

struct SoilSettings {
  double density = 1218.0;  // rho_0, kg/m^3 (soil A)
  double damping = 0.0;     // mass-proportional damping c, 1/s
  double gravity = 9.81;    // m/s^2, acting in +y (down)
  InitialStress initial_stress = InitialStress::geostatic;
  std::optional<double> k0;    // lateral earth pressure coefficient; nu/(1-nu) when absent
  bool residual_force = true;  // add -r of the initial state (3.18) at all times
  // The defaults of a scenario too (the reader takes them from here; docs/scenario.md): updated
  // Lagrangian kinematics and the Flanagan-Belytschko stiffness form at its default strength
  // (docs/reference-landing.md: the mean drag converges with them, and the hour-glass energy
  // meets the 10 % rule).
  Kinematics kinematics = Kinematics::updated_lagrangian;
  HourglassControl hourglass = HourglassControl::flanagan_belytschko;
  // kappa (last-harkness) or s (flanagan-belytschko*), in [0, 1]
  double hourglass_strength = default_hourglass_strength(HourglassControl::flanagan_belytschko);
  // An ALE soil is remapped onto a moved mesh now and then (model.md 2.10): updated-Lagrangian
  // kinematics only.
  MeshMotion mesh_motion = MeshMotion::lagrangian;
};

// Nodal arrays (structure of arrays), index n = j*(imax+1) + i.
struct NodalState {
  std::vector<double> ux, uy;  // displacement, m
  std::vector<double> vx, vy;  // velocity at the evaluation time, m/s
  std::vector<double> ax, ay;  // acceleration, m/s^2
  // Total force of the last evaluation, N per unit width; of the nodes on the grid's sides only
  // after an evaluation with a drift of an undamped soil (the interior nodes' accelerations are
  // made from their forces in the element pass, without storing them: SoilModel step 1).
  std::vector<double> fx, fy;
  std::vector<double> mass;                    // lumped CV mass (constant), kg per unit width
  std::vector<std::uint8_t> fixed_x, fixed_y;  // prescribed (zero) velocity components
};

// Cumulative energies, J per unit width, from t = 0 (model.md 12 history columns).
struct SoilEnergies {
  double internal_work = 0.0;        // strain_energy: work of the stresses (stored + viscous)
  double boundary = 0.0;             // absorbed by transmitting boundaries
  double damping = 0.0;              // mass-proportional damping
  double hourglass = 0.0;            // removed by hour-glass control (kinetic energy or work)
  double base = 0.0;                 // stored in the springs of the firm base (4.5), booked work
  double surface_load_work = 0.0;    // work of the surface load
  double constant_force_work = 0.0;  // work of gravity and of the residual force
  double remap = 0.0;                // removed by the remaps of an ALE soil (model.md 2.10)
  // Kinetic energy carried out of a window that follows the wheel by its shifts, less what the
  // entering columns brought in (model.md 2.11).
  double window = 0.0;
};

class SoilModel {
 public:
  // Meshes below this many elements run the kernels on one thread: there, the passes are too
  // short for a team to share (a few microseconds each, and more on a loaded machine).
  static constexpr std::size_t kParallelThreshold = 4096;
  // Throws std::invalid_argument for an empty mesh, invalid settings or a roller side that is
  // not axis-aligned (a roller prescribes an axis component of the velocity, model.md 4.3), and
  // InvertedElementError for an element of the initial mesh with A <= 0.
  SoilModel(StructuredMesh mesh, std::unique_ptr<ConstitutiveModel> model, SoilSettings settings,
            BoundaryConditions boundaries);

  const StructuredMesh& mesh() const { return mesh_; }
  const SoilSettings& settings() const { return settings_; }
  const BoundaryConditions& boundaries() const { return boundaries_; }
  const ConstitutiveModel& constitutive_model() const { return *model_; }
  ConstitutiveModel& constitutive_model() { return *model_; }
  NodalState& nodes() { return nodes_; }
  const NodalState& nodes() const { return nodes_; }
  std::size_t node_count() const { return mesh_.node_count(); }
  std::size_t element_count() const { return mesh_.element_count(); }

  // Steps 1-3 above for the current displacement and velocity at time t; `dt_since_last` is the
  // time since the previous evaluation (0 for the first), the step of the material update and of
  // the energy accumulation. Returns the stable time step of the current geometry, without the
  // safety factor. Throws InvertedElementError when an element has A <= 0.
  // With `drift` (the central difference), the nodes are first drifted, row by row in the
  // element pass just before the first element that reads them (SoilDrift).
  double evaluate_forces(double t, double dt_since_last, const SoilDrift* drift = nullptr);
  // Step 5: accelerations for the coming velocity update v_new = v_before + kick_dt a (velocity-
  // proportional forces centred on it, see the .cpp), zero on prescribed components. With
  // kicked_x and kicked_y (the arrays of v_before: the central difference's kick), v_before +
  // kick_dt a is written there in the same pass, once a node's a is known.
  void accelerations_from_forces(double kick_dt, const double* v_before_x, const double* v_before_y,
                                 double* kicked_x = nullptr, double* kicked_y = nullptr);
  // Nodes whose forces a coupling (the wheel) has used in its own equations: a = F/m there.
  std::vector<std::uint8_t>& coupled_nodes() { return coupled_; }
  // Hour-glass correction of model.md 2.7.1 (last-harkness; nothing for the other controls)
  // applied to the velocities (vx, vy) in place, on the current geometry. Accumulates the kinetic
  // energy it removes.
  void apply_hourglass_correction(double* vx, double* vy);
  // Sets prescribed velocity components of (vx, vy) to zero.
  void enforce_prescribed(double* vx, double* vy) const;

  // Element fields (constant per element).
  const std::vector<double>& density() const { return density_; }  // current, kg/m^3
  const std::vector<double>& area() const { return area_; }        // current, m^2
  const std::vector<double>& initial_area() const { return area0_; }
  ElementFields fields() { return fields_view(); }
  const std::vector<double>& sxx() const { return sxx_; }
  const std::vector<double>& syy() const { return syy_; }
  const std::vector<double>& sxy() const { return sxy_; }
  const std::vector<double>& szz() const { return szz_; }
  const std::vector<double>& exx() const { return exx_; }
  const std::vector<double>& eyy() const { return eyy_; }
  const std::vector<double>& exy() const { return exy_; }
  // Mass of the part of CV(k) inside element e (3.10)-(3.13), k = 0..3 for local nodes 1..4.
  double cv_mass_part(std::size_t e, int k) const { return mk_[std::size_t(k)][e]; }
  // Initial stress of element e (model.md 2.4).
  double initial_syy(std::size_t e) const { return syy0_[e]; }

  const std::vector<double>& residual_force_x() const { return fres_x_; }
  const std::vector<double>& residual_force_y() const { return fres_y_; }

  const SoilEnergies& energies() const { return energies_; }
  SoilEnergies& energies() { return energies_; }
  double kinetic_energy() const;  // 1/2 sum m |v|^2 with the evaluation velocities
  // Kinetic energy with the velocities of the update that follows the last evaluation
  // (v_before + kick a; before the hour-glass correction): the one whose change the booked
  // energies account for exactly.
  double kinetic_energy_after_update() const { return kinetic_after_update_; }
  // Plastic dissipation since t = 0 (model.md 3.3), J per unit width; 0 for a soil that does not
  // yield. Part of the stress work (energies().internal_work).
  double plastic_dissipation() const;
  // Work of the constant forces (gravity and residual force), booked with the velocity updates.
  double constant_force_work() const;
  // Current nodal position.
  double x(std::size_t n) const { return mesh_.x[n] + nodes_.ux[n]; }
  double y(std::size_t n) const { return mesh_.y[n] + nodes_.uy[n]; }
  // The Flanagan-Belytschko hour-glass force on node n at the last evaluation, N/m (x, y; 0 with
  // another control). Kept for the nodes on the grid's sides, the surface among them.
  double hourglass_force_x(std::size_t n) const { return hourglass_forces_active() ? fhg_x_[n] : 0.0; }
  double hourglass_force_y(std::size_t n) const { return hourglass_forces_active() ? fhg_y_[n] : 0.0; }
  // Whether the hour-glass control is the stiffness form, whose springs hold energy (2.7.2).
  bool hourglass_springs() const {
    return hourglass_forces_active() && (settings_.hourglass == HourglassControl::flanagan_belytschko ||
                                         settings_.hourglass == HourglassControl::assumed_strain);
  }
  // Whether the bottom has the springs of a firm base (model.md 4.5).
  bool has_firm_base() const { return !base_springs_.empty(); }
  // Wave speeds of the undeformed soil, m/s.
  double dilatational_wave_speed() const;
  double bending_modulus() const;  // E' of the assumed-strain hour-glass form, Pa
  double shear_wave_speed() const;
  // Number of element updates done so far (for the speed report).
  std::uint64_t element_updates() const { return element_updates_; }
  // Element with the smallest stable time step at the last evaluation (the critical element).
  std::size_t critical_element() const;
  // The shape quality of the mesh at the last evaluation (model.md 2.9): the extremes over the
  // elements, and the element with the smallest scaled Jacobian.
  struct MeshQuality {
    double min_scaled_jacobian = 1.0;      // smallest sin(theta_k) over all corners
    double min_corner_angle_deg = 90.0;    // smallest corner angle
    double max_corner_angle_deg = 90.0;    // largest corner angle
    double max_aspect_ratio = 1.0;         // largest l_max^2 / A
    std::size_t worst_element = 0;         // the element of the smallest scaled Jacobian
    double worst_corner_angle_deg = 90.0;  // the angle of that corner (near 0 or near 180 deg)
    double worst_centroid_x = 0.0;         // that element's centroid x, m
    // The energy held by the stiffness form's hour-glass springs (model.md 2.7.2), J/m; 0 for the
    // other controls.
    double hourglass_stored = 0.0;
    // The soil's recoverable elastic energy from its state (ConstitutiveModel::stored_energy,
    // model.md 3.6), J/m.
    double elastic_stored = 0.0;
  };
  // The measurement of the last evaluation that measured (quality_measurements()).
  const MeshQuality& mesh_quality() const { return quality_; }
  // The shape quality is measured at every kQualityEvery-th evaluation (the first included; the
  // corner Jacobians' signs at every one); quality_measurements() counts the evaluations that
  // measured it, so that a caller reads mesh_quality() once per measurement.
  static constexpr std::uint64_t kQualityEvery = 8;
  std::uint64_t quality_measurements() const {
    return element_updates_ == 0 ? 0 : (element_updates_ / element_count() - 1) / kQualityEvery + 1;
  }
  // The current corners of element e.
  ElementGeometry current_geometry(std::size_t e) const;
  // Whether every node's displacement, velocity and acceleration are finite (the run's guard
  // against divergence, every step): each member of the team scans the node rows of its band.
  bool nodes_finite() const;

  // The remap of an ALE soil (model.md 2.10; solver/soil_remap.cpp): moves the nodes to (x_new,
  // y_new) (every node: those that stay give their place) and remaps onto the moved mesh every
  // element field, the model's history (ConstitutiveModel::state_variables) and the nodal
  // velocities (vx, vy: the integrator's; the evaluation velocities and accelerations of
  // NodalState too); rebuilds the masses, the residual force and the constant forces, and
  // returns stresses that the averaging left outside the yield surface to it. What the stored
  // energies lose is booked in energies().remap. Updated-Lagrangian kinematics only (throws
  // std::logic_error otherwise).
  struct RemapOutcome {
    double energy_removed = 0.0;         // stored elastic, hour-glass springs and kinetic, J/m
    std::size_t returned_to_yield = 0;   // elements whose stress was returned to the surface
    double courant = 0.0;                // the largest swept area over its element's area
  };
  RemapOutcome remap_to(const double* x_new, const double* y_new, double* vx, double* vy);
  std::uint64_t remaps() const { return remaps_; }
  // The energy the stiffness form's hour-glass springs of elements [begin, end) hold now (model.md
  // 2.7.2), J/m; 0 for the other controls.
  double hourglass_spring_energy(std::size_t begin, std::size_t end) const;

  // A domain that follows the wheel (model.md 2.11; solver/soil_window_shift.cpp).
  // prepare_window_shifts, once before the first shift: keeps the state of the front element
  // column at the start (its stresses and the model's history), from which every entering
  // column of the same reference geometry starts: the soil at rest, as at the start. Throws
  // std::logic_error for a model whose history is not whole per-element arrays.
  void prepare_window_shifts();
  // The surface node (i = 0, j = 0) a shift takes out of the window: its reference position and
  // its displacement.
  struct DepartedSurfaceNode {
    double x0, y0, ux, uy;
  };
  // Shifts the window by one column toward +x: node column i takes the state of column i + 1 and
  // element column i that of i + 1 (every array of the soil and the model's history, and the
  // reference coordinates, so that nothing inside changes); node column 0 and element column 0
  // leave; a column of undisturbed soil enters at the front, its nodes at (column_x, column_y)
  // (jmax + 1 values each, surface first). The new rear nodes keep what the element column that
  // left exerted on them (its current stress, hour-glass forces and weight) as a constant force,
  // so that the cut emits no wave; the masses, the residual force (3.18) and the constant forces
  // of the columns at both ends are rebuilt. carried_vx, carried_vy (may be null): the
  // integrator's half-step velocities, shifted with the nodes (0 in the entering column); the
  // kinetic energy of the balance is taken with them, else with the nodal velocities, and what
  // the shift takes out is booked in energies().window. No allocation.
  DepartedSurfaceNode shift_window(const double* column_x, const double* column_y, double* carried_vx,
                                   double* carried_vy);
  bool follows_wheel() const { return !entering_y_.empty(); }

  // Checkpoints: every state variable that influences later steps.
  void visit(Archive& a);

 private:
  struct BoundaryEdge {
    std::size_t n1, n2, element;
    BoundarySide side;
  };
  ElementFields fields_view();
  // Whether the coming evaluation measures the shape quality (kQualityEvery).
  bool measures_quality_now() const { return (element_updates_ / element_count()) % kQualityEvery == 0; }
  // The arrays a checkpoint holds (everything that influences later steps), in a fixed order.
  std::vector<std::vector<double>*> state_arrays();
  // Construction, in this order: element geometry, CV masses, mean-gradient coefficients and
  // initial stress; prescribed components; boundary edges; inverse masses; residual force.
  void compute_initial_state();
  void initialize_elements();
  void prescribe_fixed_and_roller_sides();
  void collect_boundary_edges();
  // The springs of the firm base on the bottom's transmitting edges and their stable-step term
  // (model.md 4.5); throws std::invalid_argument for a stratum not below the bottom.
  void make_firm_base();
  void compute_residual_force();
  // Element e's geometry, CV mass parts (added to its nodes' masses), mean-gradient coefficients
  // and geostatic initial stress (model.md 2.4), from the reference mesh.
  void initialize_element(std::size_t e, double k0);
  double lateral_earth_pressure() const;  // K0 of the geostatic stress: soil.k0, or nu / (1 - nu)
  void initial_hourglass_shape(std::size_t e);
  // The parts of shift_window (solver/soil_window_shift.cpp).
  double keep_cut_as_constant_force(const double* vx, const double* vy);
  void shift_arrays_one_column();
  double enter_column(const double* column_x, const double* column_y, const double* vx, const double* vy);
  // The remap's parts (solver/soil_remap.cpp): F_int(sigma_0) + m g on the current mesh; the
  // corner and nodal masses of the current mesh and densities; the element means of a nodal
  // field, remapped; the change of those means given back to the nodes.
  void static_imbalance(double* fx, double* fy) const;
  void subcell_grid(const double* x, const double* y, std::vector<double>& sx, std::vector<double>& sy) const;
  void remap_corner_masses_and_momentum(double* vx, double* vy);
  void nodal_gradients(const double* v, double* gx, double* gy) const;
  void remap_hourglass_state(const double* x_new, const double* y_new);
  void move_mesh_to(const double* x_new, const double* y_new);
  struct StoredEnergies {
    double elastic = 0.0, springs = 0.0;
  };
  StoredEnergies remap_stored_energies() const;
  double remap_kinetic_energy(const double* vx, const double* vy) const;
  void collect_remap_nodes();
  void const_force_y_from_gravity_and_residual();
  // Step 1 above, chunk by chunk (element_kernels.hpp): kinematics, constitutive update, element
  // nodal forces.
  void make_element_chunks();
  ElementPassArrays element_pass_arrays();
  ElementHourglass element_hourglass() const;
  void element_pass(double dt_since_last, const SoilDrift* drift);
  void drift_node_row(const SoilDrift& drift, std::size_t j);
  // Kinematics, constitutive update and forces of chunk b, and its smallest stable step.
  void element_chunk_pass(std::size_t b, bool updated_lagrangian, ElementHourglass hourglass,
                          const ElementPassArrays& arrays, ElementFields& f, double dt,
                          const ElementRowOutputs& out);
  // The row buffers of the element pass: per thread two rows of element forces and shapes
  // (kRowBufferArrays arrays of imax), row j in slot j % 2.
  static constexpr std::size_t kRowBufferArrays = 6;
  void reserve_row_buffers(std::size_t threads);
  ElementRowOutputs row_buffer(std::size_t thread, std::size_t j);
  // Row j of the whole-mesh arrays f1x_ .. f2y_ and (shapes per step) hg_c13_, hg_c24_.
  ElementRowOutputs stored_row(std::size_t j);
  void keep_for_side_nodes(std::size_t j, const ElementRowOutputs& row, bool whole_row);
  // ux_prev_, uy_prev_ of node row j (updated Lagrangian).
  void keep_displacement_of_node_row(std::size_t j);
  // What the nodes gather from element row j, whose forces (and shapes) are in `buffer`.
  ElementRowForces row_forces(const ElementRowOutputs& buffer, std::size_t j) const;
  static ElementRowOutputs offset(const ElementRowOutputs& r, std::size_t i) {
    auto at = [i](double* p) { return p ? p + i : nullptr; };
    return {at(r.f1x), at(r.f1y), at(r.f2x), at(r.f2y), at(r.c13), at(r.c24)};
  }
  // The shape of the Flanagan-Belytschko forces changes with the geometry (all but the
  // small-strain stiffness form).
  bool hourglass_shapes_per_step() const;
  void initial_hourglass_shapes();
  bool hourglass_forces_active() const;
  // The boundary forces at time t (transmitting edges 4.4, surface load 4.2) in two halves, on
  // the team, each member for the nodes n_begin <= n < n_end of its node rows: the terms of the
  // edges whose first node is one of them; then, once all members have theirs, the sums at those
  // nodes, edge by edge in edge order, so that every node's sums are those of one thread.
  void boundary_edge_terms(double t, std::size_t n_begin, std::size_t n_end);
  void add_boundary_edge_terms(double t, std::size_t n_begin, std::size_t n_end);
  void node_pass(std::optional<double> boundary_time);
  NodeForceArrays node_force_arrays();
  // A node on a side of the grid in the node pass: the scalar form, for any set of elements.
  void side_node_force(int i, int j);
  // Energy terms of one grid row, booked by accelerations_from_forces.
  struct RowEnergy {
    double boundary = 0.0, damping = 0.0, load = 0.0, internal = 0.0, constant = 0.0, kinetic = 0.0;
    double hourglass = 0.0, base = 0.0;
  };
  AccelerationArrays acceleration_arrays(const double* vbx, const double* vby, double* kicked_x,
                                         double* kicked_y);
  void any_node_acceleration(int i, int j, double kick_dt, const double* vbx, const double* vby,
                             double* kicked_x, double* kicked_y, RowEnergy& r);
  // The gather of the interior nodes of row j from the element rows `a` (with their
  // accelerations when interior_accelerated_), and the kick and work of those accelerated.
  void gather_interior_row(const NodeForceArrays& a, std::size_t j);
  void interior_kick_and_work(int j, double kick_dt, const AccelerationArrays& arrays,
                              RowEnergy& r) const;

  StructuredMesh mesh_;
  std::unique_ptr<ConstitutiveModel> model_;
  SoilSettings settings_;
  BoundaryConditions boundaries_;
  NodalState nodes_;

  // Element arrays.
  std::vector<double> area0_, area_, density_;
  std::array<std::vector<double>, 4> mk_;          // CV mass parts m_k,e
  std::vector<double> gx13_, gx24_, gy13_, gy24_;  // initial mean-gradient coefficients
  std::vector<double> exx_, eyy_, exy_, sxx_, syy_, sxy_, szz_;
  std::vector<double> sxx0_, syy0_, sxy0_, szz0_;  // initial stress
  // Element nodal forces of local nodes 1, 2 and, when it changes every step, the hour-glass
  // shape: only those elements the nodes of node_pass need (SoilModel::element_pass).
  std::vector<double> f1x_, f1y_, f2x_, f2y_;
  std::vector<double> hgx_, hgy_;        // hour-glass amplitudes h of model.md 2.7.1
  std::vector<double> hg_c13_, hg_c24_;  // hour-glass shape gamma_k (model.md 2.7.2), as
                                         // its coefficients (flanagan_belytschko.hpp)
  std::vector<double> hg_qx_, hg_qy_;    // generalised hour-glass forces Q (2.7.2)
  std::vector<double> hg_stiffness_;     // k_hg,0 of the small-strain stiffness form

  // Nodal arrays beyond NodalState.
  std::vector<double> fres_x_, fres_y_;    // residual force -r (3.18)
  std::vector<double> fconst_y_;           // m g + fres_y, the constant vertical force
  std::vector<double> fbnd_x_, fbnd_y_;    // transmitting-boundary forces
  std::vector<double> fload_x_, fload_y_;  // surface-load forces
  std::vector<double> fbase_x_, fbase_y_;  // forces of the firm base's springs (4.5)
  std::vector<double> fhg_x_, fhg_y_;      // hour-glass forces (flanagan-belytschko*)
  std::vector<double> dash_x_, dash_y_;    // diagonal dashpot coefficients of boundary nodes
  std::vector<std::uint8_t> coupled_;      // nodes in the equations of a coupling
  std::vector<std::uint8_t> on_boundary_;  // nodes of transmitting or loaded edges
  std::vector<double> inv_mass_;           // 1 / m
  std::vector<double> ux_prev_, uy_prev_;  // displacement of the previous evaluation (UL)
  std::vector<BoundaryEdge> transmitting_edges_, surface_edges_;
  // What an edge adds at its nodes: the forces at its first and its second node and (transmitting
  // edges) the dashpot coefficient at both, and the forces of the firm base's spring (s1, s2).
  struct BoundaryEdgeTerms {
    double f1x, f1y, f2x, f2y, kx, ky;
    double s1x = 0.0, s1y = 0.0, s2x = 0.0, s2y = 0.0;
  };
  // Per transmitting edge, its spring of the firm base (length 0 on the sides); empty without a
  // firm base.
  std::vector<FirmBaseSpring> base_springs_;
  // The springs' term of the stable step: the largest K_n / (4 m_n) over the bottom's nodes, 1/s^2.
  double base_inverse_dt2_ = 0.0;
  std::vector<BoundaryEdgeTerms> transmitting_terms_, surface_terms_;  // per edge, of the pass
  std::vector<std::size_t> boundary_nodes_;

  // The chunks of the element pass, in element order, and their results (reduced in chunk order:
  // deterministic).
  std::vector<ElementChunk> chunks_;
  std::size_t chunks_per_row_ = 0;
  std::vector<double> row_buffers_;
  std::vector<std::uint8_t> interior_row_done_;  // node rows whose interior the element pass did
  std::vector<double> block_min_dt2_;
  std::vector<std::int64_t> block_inverted_;
  std::vector<ChunkStability> block_quality_;  // per chunk: its shape quality (model.md 2.9)
  MeshQuality quality_;
  void measure_mesh_quality();
  static constexpr std::size_t kEnergyTerms = 8;  // booked per row by accelerations_from_forces
  std::vector<double> row_sums_, row_energy_;     // per grid row j partial sums of the node passes
  static double sum_rows(const std::vector<double>& rows);
  std::vector<double> fint_x_, fint_y_;  // element forces gathered at the nodes (internal work)
  // Whether the last evaluation made the interior nodes' accelerations in its gather (the
  // central difference, an undamped soil): their forces (fx, fy, fint, fhg) are then not stored,
  // and each row's work coefficients are. accelerated_with_: that evaluation's drift, whose
  // half-step velocities are the v_before of the work terms.
  bool interior_accelerated_ = false;
  SoilDrift accelerated_with_;
  std::vector<NodeWorkCoefficients> row_work_;  // per grid row j
  double kinetic_after_update_ = 0.0;

  SoilEnergies energies_;
  bool first_evaluation_ = true;
  bool parallel_ = false;  // meshes of kParallelThreshold elements and more
  // The threads of the element and node passes: omp_get_max_threads() of them for a parallel
  // mesh (the count the run's --threads sets), resized when that count changes; 1 otherwise. On
  // the heap: its threads refer to it, and the model stays movable.
  std::unique_ptr<ThreadTeam> team_ = std::make_unique<ThreadTeam>();
  ThreadTeam& thread_team();
  // The element rows of each member's band, in proportion to its speed (solver/row_balance.hpp;
  // equal bands until the element pass has set them for the team's size). The node pass, the
  // accelerations and the Last-Harkness correction give each member the node rows of its band
  // (the last member also the top one), and the correction's amplitudes the chunks of its
  // element rows.
  RowBalance bands_;
  TeamSlice element_rows_of(std::size_t member) const;
  TeamSlice node_rows_of(std::size_t member) const;
  std::size_t critical_chunk_ = 0;  // the first chunk with the smallest stable step
  std::uint64_t element_updates_ = 0;
  // The remap of an ALE soil and its scratch (sized at the first remap): the element grid's, and
  // the subcell grid's of the corner masses and the nodal momenta.
  SweptRemap remap_, sub_remap_;
  std::vector<double> sub_x_old_, sub_y_old_, sub_x_new_, sub_y_new_, sub_density_;
  std::vector<double> remap_density_;
  double stable_modulus_ = 0.0;  // the model's stable-step modulus the last element pass took  // the element densities for the mass fluxes of per-mass state
  // Per node: d(vx)/dx, d(vy)/dx, d(vx)/dy, d(vy)/dy, and the momenta of the remap.
  std::vector<double> node_gx_, node_gy_, node_wx_, node_wy_, node_px_, node_py_;
  std::vector<double> hg_ax_, hg_ay_;  // the hour-glass amplitudes K^-1 Q of the remap
  std::vector<double> remap_x_old_, remap_y_old_, remap_dx_, remap_dy_, remap_ex_, remap_ey_, remap_fx_,
      remap_fy_;
  std::vector<StateVariable> state_variables_;  // the model's, once its history is allocated
  std::vector<std::size_t> remap_nodes_;  // the nodes of the remap's active elements
  std::vector<std::uint32_t> remap_node_stamp_;
  std::uint32_t remap_stamp_ = 0;
  std::uint64_t remaps_ = 0;
  // A window that follows the wheel: the state every entering element column starts from (per
  // row j: the front column's initial stresses, then the model's history arrays), the reference
  // y of that column's nodes and the plastic dissipation of the columns that
  // left.
  std::vector<double> entering_state_, entering_y_;
  double departed_dissipation_ = 0.0;
};

// Thrown by SoilModel::evaluate_forces for an element whose area is not positive (model.md 2.2,
// 11).
// An element is inverted when one of its corner Jacobians is not positive (model.md 2.9); the
// error names its corners (current coordinates) and their Jacobians.
struct InvertedElementError : std::runtime_error {
  InvertedElementError(std::size_t e, int i, int j, double a, const ElementGeometry& corners);
  std::size_t element;
  int i, j;
  double area;
  ElementGeometry corners;
  std::array<double, 4> corner_jacobian;
};

}  // namespace wheelsoil
