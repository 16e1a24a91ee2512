#pragma once
// The soil, optionally coupled to a body in contact with it (the wheel), as an ExplicitSystem.
#include <vector>

#include "solver/explicit_system.hpp"
#include "solver/soil_model.hpp"

namespace wheelsoil {

// A body that interacts with the soil through forces on soil nodes (the rigid wheel, SPEC 5).
class SoilCoupling {
 public:
  virtual ~SoilCoupling() = default;
  // The body's own degrees of freedom.
  virtual std::vector<DofBlock> dof_blocks() = 0;
  // Called after the soil forces are known (without the coupling forces): adds the coupling
  // forces to soil.nodes().fx/fy and sets the body's accelerations. v_before: velocities before
  // the coming update v_new = v_before + kick_dt a, in the order of the system's DofBlocks
  // (soil x, soil y, then the body's blocks).
  virtual void couple(SoilModel& soil, double t, double kick_dt,
                      const std::vector<const double*>& v_before) = 0;
  // Called after the velocity update (hour-glass correction done) with the same arrays.
  virtual void after_velocity_update(SoilModel&, const std::vector<double*>&) {}
};

class SoilSystem final : public ExplicitSystem {
 public:
  explicit SoilSystem(SoilModel& soil, SoilCoupling* coupling = nullptr)
      : soil_(soil), coupling_(coupling) {}
  std::vector<DofBlock> dof_blocks() override;
  double compute_forces(double t, double dt_since_last) override {
    return soil_.evaluate_forces(t, dt_since_last);
  }
  void compute_accelerations(double t, double kick_dt,
                             const std::vector<const double*>& v_before) override;
  void correct_velocities(const std::vector<double*>& v) override;

 private:
  SoilModel& soil_;
  SoilCoupling* coupling_;
};

}  // namespace wheelsoil
