#pragma once
// Linear elastic, perfectly plastic plane-strain soil (model.md 3.3.1), for any return mapping in
// principal stresses (Mohr-Coulomb: material/mohr_coulomb.cpp, Drucker-Prager:
// material/drucker_prager.cpp). Each step: the elastic trial of model.md 3.1 (with the stress
// already turned by the caller under updated-Lagrangian kinematics, and the plastic strain turned
// here with the same spin), then the return of the trial to the yield surface.
#include <string>
#include <utility>
#include <vector>

#include "material/constitutive_model.hpp"
#include "material/linear_elastic.hpp"
#include "material/plastic_state.hpp"
#include "material/principal_return.hpp"

namespace wheelsoil {

template <class Return>
class ElasticPerfectlyPlastic final : public ConstitutiveModel {
 public:
  ElasticPerfectlyPlastic(std::string name, double youngs_modulus, double poisson_ratio,
                          const IsotropicModuli& moduli, Return surface)
      : name_(std::move(name)), law_(youngs_modulus, poisson_ratio), surface_(std::move(surface)) {
    law_.g = moduli.shear;
  }
  std::string name() const override { return name_; }
  void allocate_history(std::size_t element_count) override {
    history_.assign(PlasticState::kArrays * element_count, 0.0);
    plastic_.bind(history_.data(), element_count);
  }
  // The elastic trial of the whole block, then the return of the elements that may yield
  // (PlasticState::return_block); each element's arithmetic is the same as one at a time.
  void update_stress(const StrainIncrementBlock& b, ElementFields& f) override {
    law_.add_increments(f, b.begin, b.end, b.dexx, b.deyy, b.dexy);
    if (b.spin_dt) plastic_.rotate_block(b.begin, b.end, b.spin_dt);
    plastic_.return_block(surface_, f, b.begin, b.end, b.area, [](std::size_t, const PlaneTensor&) {});
  }
  double constrained_modulus() const override { return law_.c11; }
  double shear_modulus() const override { return law_.g; }
  double poisson_ratio() const override { return law_.nu; }
  std::vector<StateVariable> state_variables() override { return plastic_.variables(); }
  std::size_t history_size() const override { return history_.size(); }
  double* history_data() override { return history_.data(); }
  const PlasticState* plastic_state() const override { return &plastic_; }
  std::size_t admit_initial_stress(ElementFields& f, std::size_t count) override {
    initially_yielded_ = 0;
    for (std::size_t e = 0; e < count; ++e)
      initially_yielded_ += PlasticState::admit(surface_, f, e) ? 1 : 0;
    return initially_yielded_;
  }
  std::size_t return_to_yield_surface(ElementFields& f, std::size_t begin, std::size_t end) override {
    std::size_t moved = 0;
    for (std::size_t e = begin; e < end; ++e) moved += PlasticState::admit(surface_, f, e) ? 1 : 0;
    return moved;
  }
  std::vector<std::pair<std::string, double>> derived_quantities() const override {
    std::vector<std::pair<std::string, double>> q;
    if (surface_.has_apex()) q.emplace_back("apex_stress", surface_.apex_stress());
    q.emplace_back("initially_yielded_elements", double(initially_yielded_));
    return q;
  }
  const Return& surface() const { return surface_; }

 private:
  std::string name_;
  PlaneStrainElasticity law_;
  Return surface_;
  std::vector<double> history_;
  PlasticState plastic_;
  std::size_t initially_yielded_ = 0;
};

}  // namespace wheelsoil
