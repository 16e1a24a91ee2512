#include "material/standard_linear_solid.hpp"

#include <stdexcept>

#include "material/hereditary_integral.hpp"

namespace wheelsoil {

StandardLinearSolid::StandardLinearSolid(const StandardLinearSolidParameters& p)
    : e2_(p.e2),
      e1_(p.e2 / p.e2_over_e1),
      nu_(p.poisson_ratio),
      e2_over_eta1_(p.e2_over_eta1),
      unloading_ratio_(p.unloading_ratio) {
  if (!(e2_ > 0.0)) throw std::invalid_argument("E2 must be positive");
  if (!(nu_ > -1.0 && nu_ < 0.5)) throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  if (!(p.e2_over_e1 > 0.0)) throw std::invalid_argument("E2/E1 must be positive");
  if (!(e2_over_eta1_ > 0.0)) throw std::invalid_argument("E2/eta1 must be positive");
  if (!(unloading_ratio_ > 0.0 && unloading_ratio_ <= 1.0))
    throw std::invalid_argument("unloading_ratio must lie in (0, 1]");
  g_ = p.shear_modulus ? *p.shear_modulus : e2_ / (2.0 * (1.0 + nu_));
  if (!(g_ > 0.0)) throw std::invalid_argument("shear modulus must be positive");
  c11_ = e2_ * (1.0 - nu_) / ((1.0 + nu_) * (1.0 - 2.0 * nu_));
  c12_ = e2_ * nu_ / ((1.0 + nu_) * (1.0 - 2.0 * nu_));
  const double eta1 = e2_ / e2_over_eta1_;
  relaxation_time_ = eta1 / (e1_ + e2_);  // (2.44)
}

void StandardLinearSolid::allocate_history(std::size_t element_count) {
  n_ = element_count;
  history_.assign(3 * n_, 0.0);
}

void StandardLinearSolid::update_stress(const StrainIncrementBlock& b, ElementFields& f) {
  const HereditaryStep step(b.dt, relaxation_time_, e2_over_eta1_);
  const double a = nu_ / (1.0 - nu_);
  const double deviatoric = c11_ * (1.0 - 2.0 * nu_) / (1.0 - nu_);  // = E2/(1+nu), "2 G" of normals
  double* ixx = history_.data();
  double* iyy = ixx + n_;
  double* ixy = iyy + n_;
  for (std::size_t k = 0, e = b.begin; e < b.end; ++k, ++e) {
    double hxx = ixx[e], hyy = iyy[e], hxy = ixy[e];
    if (b.spin_dt) {  // Jaumann rotation of the history tensor: dI = (W I - I W) dt
      const double w = b.spin_dt[k];
      const double rxx = 2.0 * w * hxy, rxy = w * (hyy - hxx);
      hxx += rxx;
      hyy -= rxx;
      hxy += rxy;
    }
    const double nxx = step.advance(hxx, f.exx[e] - b.dexx[k], f.exx[e]);
    const double nyy = step.advance(hyy, f.eyy[e] - b.deyy[k], f.eyy[e]);
    const double nxy = step.advance(hxy, f.exy[e] - b.dexy[k], f.exy[e]);
    const double dixx = nxx - hxx, diyy = nyy - hyy, dixy = nxy - hxy;
    ixx[e] = nxx;
    iyy[e] = nyy;
    ixy[e] = nxy;

    double dsxx = c11_ * (b.dexx[k] + a * b.deyy[k] - (1.0 - 2.0 * nu_) / (1.0 - nu_) * (2.0 * dixx - diyy) / 3.0);
    double dsyy = c11_ * (b.deyy[k] + a * b.dexx[k] - (1.0 - 2.0 * nu_) / (1.0 - nu_) * (2.0 * diyy - dixx) / 3.0);
    double dsxy = 2.0 * g_ * (b.dexy[k] - dixy);
    double dszz = c12_ * (b.dexx[k] + b.deyy[k]) + deviatoric * (dixx + diyy) / 3.0;
    const double ev_new = f.exx[e] + f.eyy[e];
    const double dev = b.dexx[k] + b.deyy[k];
    if (ev_new < 0.0 && dev > 0.0) {  // compressive and decreasing in magnitude: unloading
      dsxx *= unloading_ratio_;
      dsyy *= unloading_ratio_;
      dsxy *= unloading_ratio_;
      dszz *= unloading_ratio_;
    }
    f.sxx[e] += dsxx;
    f.syy[e] += dsyy;
    f.sxy[e] += dsxy;
    f.szz[e] += dszz;
  }
}

}  // namespace wheelsoil
