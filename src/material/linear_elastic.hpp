#pragma once
// Linear elastic plane-strain soil (model.md 3.1), in incremental form:
// d(sxx) = C11 dexx + C12 deyy, d(syy) = C12 dexx + C11 deyy, d(sxy) = 2 G dexy,
// d(szz) = nu (d(sxx) + d(syy)). With small strain the sum of increments is the total law of 3.1.
#include "material/constitutive_model.hpp"
#include "material/soil_a_defaults.hpp"

namespace wheelsoil {

// The plane-strain law of model.md 3.1 from E and nu, and its increment for a block of elements
// (shared by the linear elastic soil and the elastic trial of the elasto-plastic ones).
struct PlaneStrainElasticity {
  double nu = 0.0, c11 = 0.0, c12 = 0.0, g = 0.0;
  PlaneStrainElasticity() = default;
  PlaneStrainElasticity(double youngs_modulus, double poisson_ratio)
      : nu(poisson_ratio),
        c11(youngs_modulus * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu))),
        c12(youngs_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))),
        g(youngs_modulus / (2.0 * (1.0 + nu))) {}
  // The increment of the elements [begin, end) of f from strain increments indexed from 0 for
  // `begin`, in one loop over arrays that do not overlap, which the compiler vectorises (the same
  // arithmetic element by element, so the same bits).
  void add_increments(ElementFields& f, std::size_t begin, std::size_t end, const double* dexx, const double* deyy,
                      const double* dexy) const {
    double* __restrict sxx = f.sxx + begin;
    double* __restrict syy = f.syy + begin;
    double* __restrict sxy = f.sxy + begin;
    double* __restrict szz = f.szz + begin;
    const double* __restrict dx = dexx;
    const double* __restrict dy = deyy;
    const double* __restrict dxy = dexy;
    for (std::size_t k = 0; k < end - begin; ++k) {
      const double dsxx = c11 * dx[k] + c12 * dy[k], dsyy = c12 * dx[k] + c11 * dy[k];
      sxx[k] += dsxx;
      syy[k] += dsyy;
      sxy[k] += 2.0 * g * dxy[k];
      szz[k] += nu * (dsxx + dsyy);
    }
  }
};

struct LinearElasticParameters {
  double youngs_modulus = kSoilAYoungsModulus;  // E, Pa
  double poisson_ratio = kSoilAPoisson;         // nu, -, in (-1, 0.5)
};

class LinearElastic final : public ConstitutiveModel {
 public:
  explicit LinearElastic(const LinearElasticParameters& p);
  std::string name() const override { return "elastic"; }
  void allocate_history(std::size_t) override {}
  void update_stress(const StrainIncrementBlock& block, ElementFields& fields) override;
  double constrained_modulus() const override { return law_.c11; }
  double shear_modulus() const override { return law_.g; }
  double poisson_ratio() const override { return law_.nu; }
  std::size_t history_size() const override { return 0; }
  double* history_data() override { return nullptr; }

 private:
  PlaneStrainElasticity law_;
};

}  // namespace wheelsoil
