#include "solver/integrator.hpp"

#include <omp.h>

#include <stdexcept>

#include "solver/dof_updates.hpp"

namespace wheelsoil {

namespace {

// Systems with fewer degrees of freedom update on one thread (a parallel region costs more than
// the work there; the soil's element threshold, solver/soil_model.hpp, is of the same size).
constexpr std::size_t kParallelDofs = 8192;

std::size_t dof_count(const std::vector<DofBlock>& blocks) {
  std::size_t n = 0;
  for (const DofBlock& b : blocks) n += b.size;
  return n;
}

// Calls update(block, begin, end) over the degrees of freedom of every block, the threads
// sharing each block's range in static slices (no barrier between blocks); `update` loops over
// [begin, end) itself (solver/dof_updates.hpp), so that the loop over raw arrays vectorises. Each
// degree of freedom is updated by itself, so the result is the same for any number of threads.
template <class Update>
void for_each_dof(const std::vector<DofBlock>& blocks, Update update) {
#pragma omp parallel if (dof_count(blocks) >= kParallelDofs)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()),
                      t = std::size_t(omp_get_thread_num());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const std::size_t size = blocks[b].size;
      update(b, size * t / threads, size * (t + 1) / threads);
    }
  }
}

}  // namespace

IntegratorKind parse_integrator_kind(const std::string& word) {
  if (word == "central-difference") return IntegratorKind::central_difference;
  if (word == "newmark-explicit") return IntegratorKind::newmark_explicit;
  if (word == "predictor-corrector") return IntegratorKind::predictor_corrector;
  throw std::invalid_argument(
      "expected one of central-difference, newmark-explicit, predictor-corrector; found \"" + word +
      "\"");
}

const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::central_difference:
      return "central-difference";
    case IntegratorKind::newmark_explicit:
      return "newmark-explicit";
    case IntegratorKind::predictor_corrector:
      return "predictor-corrector";
  }
  return "?";
}

double Integrator::choose_dt(double stable) const {
  return control_.fixed_dt ? *control_.fixed_dt : control_.safety * stable;
}

void Integrator::visit(Archive& a) {
  a.value("integrator.time", time_);
  a.value("integrator.last_dt", last_dt_);
  a.value("integrator.stable_dt", stable_dt_);
  a.value("integrator.next_dt", next_dt_);
}

void CentralDifference::visit(Archive& a) {
  Integrator::visit(a);
  for (auto& v : v_half_) a.array("integrator.v_half", v);
}

void PredictorCorrector::visit(Archive& a) {
  Integrator::visit(a);
  for (auto& v : v_pred_) a.array("integrator.v_pred", v);
}

void CentralDifference::initialize(ExplicitSystem& system, double t0) {
  blocks_ = system.dof_blocks();
  v_half_.clear();
  for (const DofBlock& b : blocks_) v_half_.emplace_back(b.v, b.v + b.size);  // v^0
  v_half_ptr_.clear();
  v_half_cptr_.clear();
  for (auto& v : v_half_) v_half_ptr_.push_back(v.data()), v_half_cptr_.push_back(v.data());
  time_ = t0;
  stable_dt_ = system.compute_forces(t0, 0.0);
  next_dt_ = choose_dt(stable_dt_);
  const double kick_dt = 0.5 * next_dt_;  // starting formula v^{1/2} = v^0 + (dt/2) a^0 (3.24)
  system.compute_accelerations_and_kick(t0, kick_dt, blocks_, v_half_cptr_, v_half_ptr_);
}

void CentralDifference::step(ExplicitSystem& system) {
  // v_half_ holds v^{n+1/2} already: the kick was part of the last compute_accelerations_and_kick.
  const double dt = next_dt_;
  system.correct_velocities(v_half_ptr_);
  time_ += dt;
  last_dt_ = dt;
  stable_dt_ = system.drift_and_compute_forces(time_, dt, blocks_, v_half_cptr_);
  next_dt_ = choose_dt(stable_dt_);
  const double kick_dt = 0.5 * (dt + next_dt_);  // dt^n = (dt^{n-1/2} + dt^{n+1/2}) / 2
  system.compute_accelerations_and_kick(time_, kick_dt, blocks_, v_half_cptr_, v_half_ptr_);
}

PredictorCorrector::PredictorCorrector(TimeStepControl control, double beta, double gamma)
    : Integrator(control), beta_(beta), gamma_(gamma) {
  if (!(beta >= 0.0 && beta <= 0.5)) throw std::invalid_argument("beta must lie in [0, 0.5]");
  if (!(gamma >= 0.5 && gamma <= 1.0)) throw std::invalid_argument("gamma must lie in [0.5, 1]");
}

void PredictorCorrector::initialize(ExplicitSystem& system, double t0) {
  blocks_ = system.dof_blocks();
  v_pred_.clear();
  for (const DofBlock& b : blocks_) v_pred_.emplace_back(b.v, b.v + b.size);
  v_pred_cptr_.clear();
  v_ptr_.clear();
  for (const auto& v : v_pred_) v_pred_cptr_.push_back(v.data());
  for (const DofBlock& b : blocks_) v_ptr_.push_back(b.v);
  time_ = t0;
  stable_dt_ = system.compute_forces(t0, 0.0);
  next_dt_ = choose_dt(stable_dt_);
  // a^0; the first velocity update v~ + gamma dt a follows the first predictor.
  system.compute_accelerations(t0, gamma_ * next_dt_, v_pred_cptr_);
}

void PredictorCorrector::step(ExplicitSystem& system) {
  const double dt = next_dt_;
  for_each_dof(blocks_, [&](std::size_t b, std::size_t begin, std::size_t end) {
    const DofBlock& blk = blocks_[b];
    newmark_predict(blk.d + begin, blk.v + begin, v_pred_[b].data() + begin, blk.a + begin, dt,
                    beta_, gamma_, end - begin);
  });
  time_ += dt;
  last_dt_ = dt;
  stable_dt_ = system.compute_forces(time_, dt);
  system.compute_accelerations(time_, gamma_ * dt, v_pred_cptr_);
  for_each_dof(blocks_, [&](std::size_t b, std::size_t begin, std::size_t end) {
    const DofBlock& blk = blocks_[b];
    newmark_correct(blk.d + begin, blk.v + begin, v_pred_[b].data() + begin, blk.a + begin, dt,
                    beta_, gamma_, end - begin);
  });
  system.correct_velocities(v_ptr_);
  next_dt_ = choose_dt(stable_dt_);
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, TimeStepControl control,
                                            double beta, double gamma) {
  switch (kind) {
    case IntegratorKind::central_difference:
      return std::make_unique<CentralDifference>(control);
    case IntegratorKind::newmark_explicit:
      return std::make_unique<PredictorCorrector>(control, 0.0, 0.5);
    case IntegratorKind::predictor_corrector:
      return std::make_unique<PredictorCorrector>(control, beta, gamma);
  }
  throw std::invalid_argument("unknown integrator");
}

}  // namespace wheelsoil
