#pragma once
// soil.model = "modified-cam-clay" (model.md 3.3.6): a soil that compacts. The critical state
// model of Roscoe & Burland (1968) with the return of material/cam_clay_return.hpp, element by
// element; the plastic state of the elasto-plastic soils (plastic_state.hpp) and, per element, the
// specific volume v = 1 + e and the preconsolidation pressure p_c.
//
// Initial state (admit_initial_stress): v = 1 + initial_void_ratio everywhere; p_c the larger of
// preconsolidation_pressure and overconsolidation_ratio times the p_c of the surface through the
// initial stress (p + q^2 / (M^2 p)): with the defaults a normally consolidated soil under a small
// preconsolidation of its own.
//
// The moduli depend on the state, so the model gives two kinds: the stable step takes the largest
// over the elements of the constrained modulus at the end of the last update times that update's
// growth of p (stable_step_modulus: a step that compresses as much again stiffens as much again;
// kept in the history for checkpoints); what needs one modulus for the whole soil (the hour-glass
// scale, the transmitting boundaries, the firm base) takes the mean of the initial state's moduli.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "material/cam_clay_return.hpp"
#include "material/constitutive_model.hpp"
#include "material/plastic_state.hpp"

namespace wheelsoil {

struct ModifiedCamClayParameters {
  CamClayParameters law;
  double initial_void_ratio = 0.0;        // e_0
  double preconsolidation_pressure = 0.0; // p_c of the soil's own history, Pa
  double overconsolidation_ratio = 1.0;   // R >= 1 on the p_c through the initial stress
};

class ModifiedCamClay final : public ConstitutiveModel {
 public:
  // Throws ParameterError for parameters that do not make a model (kappa >= lambda).
  explicit ModifiedCamClay(const ModifiedCamClayParameters& p);
  std::string name() const override { return "modified-cam-clay"; }
  void allocate_history(std::size_t element_count) override;
  void update_stress(const StrainIncrementBlock& block, ElementFields& fields) override;
  double constrained_modulus() const override { return reference_.bulk + 4.0 * reference_.shear / 3.0; }
  double shear_modulus() const override { return reference_.shear; }
  double stable_step_modulus() const override;
  double poisson_ratio() const override { return p_.law.poisson; }
  // The volumetric spring along the unloading line, kappa / v (p - p_0) (with the linear law below
  // p_min), and the shear spring (q^2 - q_0^2) / (6 G) at the current G, per volume.
  double stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                       std::size_t begin, std::size_t end) const override;
  std::vector<StateVariable> state_variables() override;
  std::size_t history_size() const override { return history_.size(); }
  double* history_data() override { return history_.data(); }
  const PlasticState* plastic_state() const override { return &plastic_; }
  std::size_t admit_initial_stress(ElementFields& f, std::size_t count) override;
  bool history_from_initial_stress() const override { return true; }
  std::size_t return_to_yield_surface(ElementFields& f, std::size_t begin, std::size_t end) override;
  std::vector<std::pair<std::string, double>> derived_quantities() const override;
  // The void ratio e = v - 1 and the preconsolidation pressure p_c (Pa).
  std::vector<ReportedField> reported_fields() const override {
    return {{"void_ratio", specific_volume(), -1.0}, {"preconsolidation_pressure", preconsolidation_pressure(), 0.0}};
  }
  const double* specific_volume() const { return history_.data() + PlasticState::kArrays * n_; }
  const double* preconsolidation_pressure() const { return specific_volume() + n_; }

 private:
  double* specific_volume_data() { return history_.data() + PlasticState::kArrays * n_; }
  double* preconsolidation_data() { return specific_volume_data() + n_; }
  double* step_modulus_data() { return preconsolidation_data() + n_; }
  const double* step_modulus_data() const { return history_.data() + (PlasticState::kArrays + 2) * n_; }
  double constrained_of(double p, double v) const;
  double step_modulus(double p_start, double p_end, double v) const;

  ModifiedCamClayParameters p_;
  CamClayModuli reference_{};
  std::size_t n_ = 0;
  // The plastic state [7 n], v [n], p_c [n], and each element's bound of the next step's
  // constrained modulus [n] (stable_step_modulus).
  std::vector<double> history_;
  PlasticState plastic_;
  std::size_t initially_moved_ = 0;
  std::atomic<std::size_t> failed_returns_{0};  // CamClayStep::failed, over the run
};

}  // namespace wheelsoil
