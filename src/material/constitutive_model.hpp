#pragma once
// Interface of the soil constitutive models (model.md 3).
//
// A model advances the stress of a contiguous block of elements from the strain increment of
// the step. Models are called once per block (not once per element) so that the virtual call
// costs nothing in the time loop. A new constitutive law is one new file implementing this
// interface and registering itself with its scenario keys (material/model_registry.hpp).
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "material/state_variable.hpp"

namespace wheelsoil {

// Per-element fields shared by the kinematics and the models: one array per component
// (structure of arrays), indexed by element. Stress is total (initial stress included),
// continuum sign convention (tension positive); strains are tensor components.
struct ElementFields {
  double* exx = nullptr;  // total strain
  double* eyy = nullptr;
  double* exy = nullptr;  // tensor shear strain (half the engineering strain)
  double* sxx = nullptr;  // total stress, Pa
  double* syy = nullptr;
  double* sxy = nullptr;
  double* szz = nullptr;  // out-of-plane stress (plane strain), Pa
};

// The initial stress of every element (read-only), Pa.
struct InitialStressFields {
  const double* sxx;
  const double* syy;
  const double* sxy;
  const double* szz;
};

// One block of elements [begin, end): strain increments of the step, indexed from 0 for
// `begin`; the total strain in ElementFields already holds the new value.
struct StrainIncrementBlock {
  std::size_t begin = 0;
  std::size_t end = 0;
  const double* dexx = nullptr;
  const double* deyy = nullptr;
  const double* dexy = nullptr;
  // Rotation increment w dt of the material (w = spin W_xy = (dvx/dy - dvy/dx)/2) for the
  // Jaumann rate in the updated-Lagrangian kinematics, or nullptr for small strain. Models rotate
  // their tensor-valued history with it; the stress itself is rotated by the caller.
  const double* spin_dt = nullptr;
  // Current element areas, m^2 per unit width, indexed by element (as ElementFields): the
  // plastic dissipation of an element is its dissipation density times its area.
  const double* area = nullptr;
  double dt = 0.0;  // s
};

class PlasticState;

class ConstitutiveModel {
 public:
  virtual ~ConstitutiveModel() = default;
  virtual std::string name() const = 0;
  // Allocates the history of `element_count` elements (called once, before the time loop).
  virtual void allocate_history(std::size_t element_count) = 0;
  // Advances the stress of the elements of `block` (model.md 3.1, 3.2).
  virtual void update_stress(const StrainIncrementBlock& block, ElementFields& fields) = 0;
  // Instantaneous constrained (P-wave) modulus C11, Pa: gives c_d for the stable time step
  // (model.md 2.6) and for the transmitting boundaries (model.md 4.4).
  virtual double constrained_modulus() const = 0;
  // The constrained modulus the stable time step takes, Pa: an upper bound of every element's
  // (the constant one for a model whose moduli do not depend on its state).
  virtual double stable_step_modulus() const { return constrained_modulus(); }
  // Shear modulus G, Pa: gives c_s for the transmitting boundaries.
  virtual double shear_modulus() const = 0;
  // Long-term (relaxed) constrained and shear moduli, Pa: the stiffness of the soil under a
  // sustained load, for the springs of the firm base (model.md 4.5). The instantaneous ones for
  // a model that does not relax.
  virtual double long_term_constrained_modulus() const { return constrained_modulus(); }
  virtual double long_term_shear_modulus() const { return shear_modulus(); }
  virtual double poisson_ratio() const = 0;
  // Quantities of the model worth reporting in the summary's `derived` (name, SI value).
  virtual std::vector<std::pair<std::string, double>> derived_quantities() const { return {}; }
  // The plastic state of an elasto-plastic model (material/plastic_state.hpp), nullptr for a
  // model that does not yield.
  virtual const PlasticState* plastic_state() const { return nullptr; }
  // Returns an initial stress (elements [0, count) of f) that violates the yield condition to the
  // yield surface, before the residual force is formed (model.md 2.4, 3.3); returns the number
  // of elements it moved. Nothing to do for a model that does not yield.
  virtual std::size_t admit_initial_stress(ElementFields& /*f*/, std::size_t /*count*/) { return 0; }
  // Whether admit_initial_stress sets the history from each element's initial stress (a
  // preconsolidation through it): an element that starts later with another geostatic stress (an
  // entering column of a window on an uneven strip, model.md 2.11) cannot take a neighbour's.
  virtual bool history_from_initial_stress() const { return false; }
  // Returns the stresses of elements [0, count) that lie outside the yield surface to it, without
  // booking plastic strain (the remap of an ALE soil, model.md 2.10, whose averaging of a field on
  // the surface can leave it outside); the number of elements moved.
  // Elements [begin, end).
  virtual std::size_t return_to_yield_surface(ElementFields& /*f*/, std::size_t /*begin*/, std::size_t /*end*/) {
    return 0;
  }
  // The recoverable elastic energy of elements [begin, end) in their current state, J per unit
  // width (material/stored_energy.hpp): by default the isotropic spring of the model's moduli
  // (constrained_modulus, poisson_ratio, shear_modulus) at the elastic strain C^-1 (sigma -
  // sigma_0); a model with more springs adds theirs. `area`: the elements' current areas.
  virtual double stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                               std::size_t begin, std::size_t end) const;
  // Per-element quantities of the model's state worth writing to the fields (name, one value per
  // element; value = offset + the array's): none by default.
  struct ReportedField {
    const char* name;  // a static string
    const double* values;
    double offset;
  };
  virtual std::vector<ReportedField> reported_fields() const { return {}; }
  // The history as named per-element variables (material/state_variable.hpp), for the remap of an
  // ALE soil: every array of history_data(), each with how it moves with the material.
  virtual std::vector<StateVariable> state_variables() { return {}; }
  // History variables, for checkpoints: size and raw access.
  virtual std::size_t history_size() const = 0;
  virtual double* history_data() = 0;
};

}  // namespace wheelsoil
