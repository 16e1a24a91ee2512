#pragma once
// The soil together with any number of bodies and of couplings between them, as one
// ExplicitSystem. Degrees of freedom: "soil.x", "soil.y", then the blocks of each body in the
// order the bodies were added.
#include <vector>

#include "solver/body.hpp"
#include "solver/coupling.hpp"
#include "solver/explicit_system.hpp"
#include "solver/soil_model.hpp"

namespace wheelsoil {

class SoilSystem final : public ExplicitSystem {
 public:
  explicit SoilSystem(SoilModel& soil) : soil_(soil) {}
  // Before the integrator is initialised; the system keeps references (the caller owns them).
  void add_body(Body& body) { bodies_.push_back(&body); }
  void add_coupling(Coupling& coupling) { couplings_.push_back(&coupling); }

  std::vector<DofBlock> dof_blocks() override;
  double compute_forces(double t, double dt_since_last) override;
  // The soil's drift row by row in its element pass; the bodies' first.
  double drift_and_compute_forces(double t, double dt, const std::vector<DofBlock>& blocks,
                                  const std::vector<const double*>& v_half) override;
  void compute_accelerations(double t, double kick_dt,
                             const std::vector<const double*>& v_before) override;
  // The soil's kick in its acceleration pass; the bodies' after the couplings have set their
  // accelerations.
  void compute_accelerations_and_kick(double t, double kick_dt, const std::vector<DofBlock>& blocks,
                                      const std::vector<const double*>& v_before,
                                      const std::vector<double*>& v_half) override;
  void correct_velocities(const std::vector<double*>& v) override;

  SoilModel& soil() { return soil_; }
  const SoilModel& soil() const { return soil_; }
  const std::vector<Body*>& bodies() const { return bodies_; }
  const std::vector<Coupling*>& couplings() const { return couplings_; }
  const DofLayout& layout() const { return layout_; }

 private:
  // The smallest of the soil's stable step and those of the bodies and couplings.
  double with_bodies_stable_step(double soil_stable) const;
  // The couplings, then the soil's accelerations (and its kick into kicked_x, kicked_y, when
  // given: SoilModel::accelerations_from_forces).
  void couple_and_accelerate(double t, double kick_dt, const std::vector<const double*>& v_before,
                             double* kicked_x, double* kicked_y);
  // A block of a body, not one of the soil's two.
  bool is_body_block(std::size_t b) const { return b != soil_x_ && b != soil_y_; }
  SoilModel& soil_;
  std::vector<Body*> bodies_;
  std::vector<Coupling*> couplings_;
  DofLayout layout_;
  std::size_t soil_x_ = 0, soil_y_ = 1;
};

}  // namespace wheelsoil
