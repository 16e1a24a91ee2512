#pragma once
// Explicit time integrators (model.md 2.5, (3.19)-(3.31)) over an ExplicitSystem.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/explicit_system.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

enum class IntegratorKind { central_difference, newmark_explicit, predictor_corrector };
IntegratorKind parse_integrator_kind(const std::string& word);  // throws std::invalid_argument
const char* to_string(IntegratorKind kind);

struct TimeStepControl {
  double safety = 0.5;             // s of model.md 2.6: dt = s * min_e(l_min,e / c_e)
  std::optional<double> fixed_dt;  // s; constant step instead of the stability-based one
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // First force evaluation at t0 with the system's initial d and v.
  virtual void initialize(ExplicitSystem& system, double t0) = 0;
  // Advances one step; on return the system holds d, v, a at the new time.
  virtual void step(ExplicitSystem& system) = 0;
  double time() const { return time_; }
  double last_dt() const { return last_dt_; }      // the step just taken, s
  double stable_dt() const { return stable_dt_; }  // limit of the current geometry (safety 1), s
  double next_dt() const { return next_dt_; }      // the step the next call will take, s
  // The state of the integrator (checkpoints; after initialize on the same system).
  virtual void visit(Archive& a);
  // The velocities the integrator carries from one step to the next, one array per DofBlock (the
  // central difference's half-step velocities); empty for an integrator whose state holds more
  // than velocities (the predictor-corrector's accelerations), which a remap cannot move.
  virtual std::vector<double*> carried_velocities() { return {}; }

 protected:
  double choose_dt(double stable) const;
  TimeStepControl control_;
  double time_ = 0.0, last_dt_ = 0.0, stable_dt_ = 0.0, next_dt_ = 0.0;
  explicit Integrator(TimeStepControl control) : control_(control) {}
};

// Central difference with half-step velocities and the starting formula (3.24); velocities at
// integer steps for the velocity-dependent forces by extrapolation (3.25):
//   v^{n+1/2} = v^{n-1/2} + dt^n a^n,  d^{n+1} = d^n + dt^{n+1/2} v^{n+1/2},
//   v^{n+1} ~ v^{n+1/2} + (dt^{n+1/2}/2) a^n,  dt^n = (dt^{n-1/2} + dt^{n+1/2}) / 2.
// The kick to v^{n+1/2} is made with a^n, in the system's pass that computes a^n
// (ExplicitSystem::compute_accelerations_and_kick); between steps the half-step velocities are
// v^{n+1/2}, and a step is: velocity corrections, drift, forces, accelerations and kick.
class CentralDifference final : public Integrator {
 public:
  explicit CentralDifference(TimeStepControl control) : Integrator(control) {}
  void initialize(ExplicitSystem& system, double t0) override;
  void step(ExplicitSystem& system) override;
  void visit(Archive& a) override;
  std::vector<double*> carried_velocities() override { return v_half_ptr_; }

 private:
  std::vector<DofBlock> blocks_;
  std::vector<std::vector<double>> v_half_;
  std::vector<double*> v_half_ptr_;
  std::vector<const double*> v_half_cptr_;
};

// Newmark predictor-corrector (3.28)-(3.31), explicit: the forces are evaluated with the
// predictors d~, v~. `newmark-explicit` is the member beta = 0, gamma = 1/2.
class PredictorCorrector final : public Integrator {
 public:
  PredictorCorrector(TimeStepControl control, double beta, double gamma);
  void initialize(ExplicitSystem& system, double t0) override;
  void step(ExplicitSystem& system) override;
  void visit(Archive& a) override;

 private:
  double beta_, gamma_;
  std::vector<DofBlock> blocks_;
  std::vector<std::vector<double>> v_pred_;
  std::vector<const double*> v_pred_cptr_;
  std::vector<double*> v_ptr_;
};

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, TimeStepControl control,
                                            double beta = 0.0, double gamma = 0.5);

}  // namespace wheelsoil
