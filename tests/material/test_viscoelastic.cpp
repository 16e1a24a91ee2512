// Three-element viscoelastic soil ("standard linear solid", model.md 3.2) against the closed forms
// of the uniaxial law (2.41)-(2.51):
//   relaxation under a constant strain eps applied at t = 0:
//     sigma(t) = psi(t) eps,  psi(t) = E1 E2/(E1+E2) + E2^2/(E1+E2) exp(-t/T),  T = eta1/(E1+E2);
//   constant strain rate eps = R t (hereditary form sigma = E2 (eps - I), k = E2/eta1):
//     I(t) = k R [ T t - T^2 (1 - exp(-t/T)) ].
// The recursion of hereditary_integral.hpp is the trapezoidal rule on the convolution integral, so
// its global error is O(dt^2): the tests check 0.5 % at dt = T/100 and an observed order of
// convergence between 1.8 and 2.2 over dt = T/50, T/100, T/200 (the theoretical order is 2; the
// band allows for the pre-asymptotic part of the error).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

#include "material/hereditary_integral.hpp"
#include "material/standard_linear_solid.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

// Parameters chosen so that T is short and E2/E1 != 1 (distinguishes E1 from E2 in the formulas).
constexpr double kE2 = 10.0e6;         // Pa
constexpr double kE2OverE1 = 2.0;      // E1 = 5 MPa
constexpr double kE2OverEta1 = 100.0;  // 1/s: eta1 = 1e5 Pa s
constexpr double kE1 = kE2 / kE2OverE1;
constexpr double kEta1 = kE2 / kE2OverEta1;
constexpr double kT = kEta1 / (kE1 + kE2);  // 6.67 ms (2.44)
constexpr double kNu = 0.25;
constexpr double kG = 3.0e6;  // independent shear modulus (reproduction mode)

StandardLinearSolidParameters params(std::optional<double> g = kG, double unloading = 1.0) {
  StandardLinearSolidParameters p;
  p.e2 = kE2;
  p.poisson_ratio = kNu;
  p.shear_modulus = g;
  p.e2_over_e1 = kE2OverE1;
  p.e2_over_eta1 = kE2OverEta1;
  p.unloading_ratio = unloading;
  return p;
}

// Relaxation function psi(t) of model.md 3.2.
double psi(double t) {
  return kE1 * kE2 / (kE1 + kE2) + kE2 * kE2 / (kE1 + kE2) * std::exp(-t / kT);
}
// Closed-form hereditary integral for eps = R t.
double integral_constant_rate(double rate, double t) {
  return kE2OverEta1 * rate * (kT * t - kT * kT * (1.0 - std::exp(-t / kT)));
}

// One element driven through a strain history by direct calls of the model interface.
class OneElement {
 public:
  explicit OneElement(const StandardLinearSolidParameters& p) : model_(p) {
    model_.allocate_history(1);
  }
  // Sets the total strain to (exx, eyy, exy) and advances the model over dt.
  void strain_to(double exx, double eyy, double exy, double dt) {
    std::array<double, 1> dexx{exx - exx_}, deyy{eyy - eyy_}, dexy{exy - exy_};
    exx_ = exx, eyy_ = eyy, exy_ = exy;
    ElementFields f{&exx_, &eyy_, &exy_, &sxx_, &syy_, &sxy_, &szz_};
    StrainIncrementBlock b{0, 1, dexx.data(), deyy.data(), dexy.data(), nullptr, nullptr, dt};
    model_.update_stress(b, f);
  }
  double sxx() const { return sxx_; }
  double syy() const { return syy_; }
  double sxy() const { return sxy_; }
  StandardLinearSolid& model() { return model_; }

 private:
  StandardLinearSolid model_;
  double exx_ = 0, eyy_ = 0, exy_ = 0, sxx_ = 0, syy_ = 0, sxy_ = 0, szz_ = 0;
};

// Observed order of convergence between two step sizes in ratio 2.
double order(double e_coarse, double e_fine) {
  return std::log2(e_coarse / e_fine);
}

void expect_second_order(const std::function<double(double)>& max_error, const char* what) {
  const double e50 = max_error(kT / 50.0), e100 = max_error(kT / 100.0),
               e200 = max_error(kT / 200.0);
  SCOPED_TRACE(what);
  std::printf("  %s: max error %.3g (T/50) %.3g (T/100) %.3g (T/200)\n", what, e50, e100, e200);
  EXPECT_LT(e100, 5e-3) << "error at dt = T/100";
  const double p1 = order(e50, e100), p2 = order(e100, e200);
  EXPECT_GT(p1, 1.8) << "errors " << e50 << " " << e100 << " " << e200;
  EXPECT_LT(p1, 2.2) << "errors " << e50 << " " << e100 << " " << e200;
  EXPECT_GT(p2, 1.8) << "errors " << e50 << " " << e100 << " " << e200;
  EXPECT_LT(p2, 2.2) << "errors " << e50 << " " << e100 << " " << e200;
}

TEST(Viscoelastic, ModelParametersAndTimeConstant) {
  StandardLinearSolid m(params());
  EXPECT_NEAR(m.relaxation_time(), kT, 1e-15);
  EXPECT_NEAR(m.relaxed_modulus(), kE1 * kE2 / (kE1 + kE2), 1e-6);
  EXPECT_DOUBLE_EQ(m.shear_modulus(), kG);
  const double c11 = kE2 * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu));
  EXPECT_NEAR(m.constrained_modulus(), c11, 1e-9 * c11);
}

// Uniaxial recursion sigma = E2 (eps - I) under a strain step eps at t = 0: the stress starts at
// E2 eps (instantaneous modulus), ends at E1 E2/(E1+E2) eps (long-term modulus), and follows
// psi(t) eps in between (time constant T).
TEST(Viscoelastic, UniaxialRelaxationMatchesClosedFormToSecondOrder) {
  const double eps = -1e-3;
  auto max_error = [&](double dt) {
    const HereditaryStep step(dt, kT, kE2OverEta1);
    double integral = 0.0;  // the step is applied at t = 0 (an evaluation with dt = 0 leaves I = 0)
    double err = std::abs(kE2 * (eps - integral) - psi(0.0) * eps) / std::abs(psi(0.0) * eps);
    const int n = int(std::lround(5.0 * kT / dt));
    for (int s = 1; s <= n; ++s) {
      integral = step.advance(integral, eps, eps);
      const double t = s * dt;
      err = std::max(err, std::abs(kE2 * (eps - integral) - psi(t) * eps) / std::abs(psi(t) * eps));
    }
    return err;
  };
  expect_second_order(max_error, "uniaxial relaxation");
  // End points: instantaneous and long-term moduli (after 20 T the exponential is 2e-9).
  const HereditaryStep step(kT / 100.0, kT, kE2OverEta1);
  double integral = 0.0;
  for (int s = 0; s < 2000; ++s) integral = step.advance(integral, eps, eps);
  EXPECT_NEAR(kE2 * (eps - integral), kE1 * kE2 / (kE1 + kE2) * eps, 1e-4 * std::abs(kE1 * eps));
  // One time constant: the excess stress has decayed to exp(-1) of its initial value.
  integral = 0.0;
  for (int s = 0; s < 100; ++s) integral = step.advance(integral, eps, eps);
  const double relaxed = kE1 * kE2 / (kE1 + kE2) * eps;
  EXPECT_NEAR((kE2 * (eps - integral) - relaxed) / (kE2 * eps - relaxed), std::exp(-1.0), 1e-4);
}

// The plane-strain model's shear component sxy = 2 G (exy - Ixy) and normal component relax with
// the same function: sxy(t) = 2 G exy psi(t)/E2, and with exx = eps, eyy = 0,
// sxx(t) = C11 { eps - (1-2nu)/(1-nu) 2 Ixx(t)/3 }, Ixx = eps (E2/(E1+E2)) (1 - exp(-t/T)).
TEST(Viscoelastic, ModelShearAndNormalRelaxationMatchClosedForm) {
  const double eps = 2e-3;
  const double c11 = kE2 * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu));
  auto sxx_exact = [&](double t) {
    const double ixx = eps * kE2 / (kE1 + kE2) * (1.0 - std::exp(-t / kT));
    return c11 * (eps - (1 - 2 * kNu) / (1 - kNu) * 2.0 * ixx / 3.0);
  };
  auto run = [&](double dt, bool shear) {
    OneElement el(params());
    if (shear)
      el.strain_to(0, 0, eps, 0.0);
    else
      el.strain_to(eps, 0, 0, 0.0);
    double err = 0.0;
    const int n = int(std::lround(5.0 * kT / dt));
    for (int s = 0; s <= n; ++s) {
      if (s > 0) {
        if (shear)
          el.strain_to(0, 0, eps, dt);
        else
          el.strain_to(eps, 0, 0, dt);
      }
      const double t = s * dt;
      if (shear) {
        const double exact = 2.0 * kG * eps * psi(t) / kE2;
        err = std::max(err, std::abs(el.sxy() - exact) / std::abs(exact));
      } else {
        err = std::max(err, std::abs(el.sxx() - sxx_exact(t)) / std::abs(sxx_exact(t)));
      }
    }
    return err;
  };
  expect_second_order([&](double dt) { return run(dt, true); }, "shear relaxation");
  expect_second_order([&](double dt) { return run(dt, false); }, "normal relaxation");
  // Instantaneous value of the shear stress is 2 G eps exactly.
  OneElement el(params());
  el.strain_to(0, 0, eps, 0.0);
  EXPECT_NEAR(el.sxy(), 2.0 * kG * eps, 1e-12 * kG * eps);
}

// Constant strain rate eps = R t from t = 0 to 5 T: the stress-strain curve
// sigma = E2 (R t - I(t)) against the closed form, uniaxial recursion and shear component. The
// error is measured relative to the largest stress of the run (the stress starts at zero).
TEST(Viscoelastic, ConstantStrainRateCurveMatchesClosedFormToSecondOrder) {
  const double rate = -0.05;  // 1/s, compressive
  auto exact = [&](double t) { return kE2 * (rate * t - integral_constant_rate(rate, t)); };
  auto uniaxial = [&](double dt) {
    const HereditaryStep step(dt, kT, kE2OverEta1);
    double integral = 0.0, err = 0.0, scale = 0.0;
    const int n = int(std::lround(5.0 * kT / dt));
    for (int s = 1; s <= n; ++s) {
      const double t = s * dt;
      integral = step.advance(integral, rate * (t - dt), rate * t);
      err = std::max(err, std::abs(kE2 * (rate * t - integral) - exact(t)));
      scale = std::max(scale, std::abs(exact(t)));
    }
    return err / scale;
  };
  auto shear = [&](double dt) {
    OneElement el(params());
    el.strain_to(0, 0, 0, 0.0);
    double err = 0.0, scale = 0.0;
    const int n = int(std::lround(5.0 * kT / dt));
    for (int s = 1; s <= n; ++s) {
      const double t = s * dt;
      el.strain_to(0, 0, rate * t, dt);
      const double ex = 2.0 * kG / kE2 * exact(t);  // sxy = 2G (exy - Ixy), same recursion
      err = std::max(err, std::abs(el.sxy() - ex));
      scale = std::max(scale, std::abs(ex));
    }
    return err / scale;
  };
  expect_second_order(uniaxial, "uniaxial constant rate");
  expect_second_order(shear, "shear constant rate");
  // Rate dependence (Fig. 2.4): at the same strain the faster test gives the larger stress, and
  // every curve lies between the relaxed (E1 E2/(E1+E2)) and instantaneous (E2) lines.
  const double strain = rate * 5.0 * kT;
  auto stress_at = [&](double r) {
    const double t = strain / r;
    return kE2 * (r * t - integral_constant_rate(r, t));
  };
  EXPECT_GT(std::abs(stress_at(10.0 * rate)), std::abs(stress_at(rate)));
  EXPECT_LT(std::abs(stress_at(rate)), kE2 * std::abs(strain));
  EXPECT_GT(std::abs(stress_at(rate)), kE1 * kE2 / (kE1 + kE2) * std::abs(strain));
}

// Unloading ratio (our reading of "unloading may be modelled by a smaller E2", model.md 3.2): the
// hereditary integrals depend on the strain only, so the stress increment of a step with the
// reduced modulus is exactly unloading_ratio times that of the reference model (ratio 1) while
// the volumetric strain is compressive and shrinking, and identical otherwise. The comparison is
// exact up to round-off (1e-12 relative).
TEST(Viscoelastic, UnloadingRatioScalesOnlyCompressiveUnloadingIncrements) {
  const double ratio = 0.4, dt = kT / 20.0;
  OneElement ref(params(kG, 1.0)), unl(params(kG, ratio));
  // Strain path: compress to -1e-3, unload to -2e-4 (still compressive), then into tension
  // +5e-4 and back to +1e-4 (tensile unloading: no reduction).
  std::vector<double> path;  // in units of 1e-4
  for (int k = -1; k >= -10; --k) path.push_back(1e-4 * k);
  for (int k = -9; k <= -2; ++k) path.push_back(1e-4 * k);
  for (int k = -1; k <= 5; ++k) path.push_back(1e-4 * k);
  for (int k = 4; k >= 1; --k) path.push_back(1e-4 * k);
  double prev = 0.0;
  double ref_sxx = 0, ref_syy = 0, ref_sxy = 0, unl_sxx = 0, unl_syy = 0, unl_sxy = 0;
  int unloading_steps = 0;
  for (double e : path) {
    // Uniaxial-strain (oedometer) path with a little shear.
    ref.strain_to(e, 0.0, 0.3 * e, dt);
    unl.strain_to(e, 0.0, 0.3 * e, dt);
    const double d_ref[3] = {ref.sxx() - ref_sxx, ref.syy() - ref_syy, ref.sxy() - ref_sxy};
    const double d_unl[3] = {unl.sxx() - unl_sxx, unl.syy() - unl_syy, unl.sxy() - unl_sxy};
    const bool unloading = e < 0.0 && e > prev;  // compressive volumetric strain, shrinking
    unloading_steps += unloading;
    for (int c = 0; c < 3; ++c) {
      const double expected = unloading ? ratio * d_ref[c] : d_ref[c];
      EXPECT_NEAR(d_unl[c], expected, 1e-12 * kE2 * 1e-3) << "strain " << e << " component " << c;
    }
    ref_sxx = ref.sxx(), ref_syy = ref.syy(), ref_sxy = ref.sxy();
    unl_sxx = unl.sxx(), unl_syy = unl.syy(), unl_sxy = unl.sxy();
    prev = e;
  }
  EXPECT_EQ(unloading_steps, 9);  // -9e-4 ... -1e-4
  // Consequence: after compressive loading and unloading with the softer modulus the element
  // keeps a larger compressive stress than the reference at the same strain (hysteresis).
  EXPECT_LT(unl_sxx, ref_sxx);
}

// Isotropic variant (shear_modulus absent): G = E2/(2(1+nu)), and then the model is isotropic: a
// pure shear exy = g gives the same shear stress as the equivalent pure shear in the 45-degree
// rotated axes, exx = -eyy = g, i.e. sxy(exy = g) = (sxx - syy)/2 (exx = g, eyy = -g), at every
// step of a viscoelastic history (round-off, 1e-12 relative). In the reproduction mode (G given)
// the two differ by the factor G / (E2/(2(1+nu))).
TEST(Viscoelastic, IsotropicVariantUsesE2AndNuAndIsFrameIndifferent) {
  const double g_iso = kE2 / (2.0 * (1.0 + kNu));
  StandardLinearSolid iso(params(std::nullopt));
  EXPECT_NEAR(iso.shear_modulus(), g_iso, 1e-9 * g_iso);
  for (auto g : {std::optional<double>{}, std::optional<double>{kG}}) {
    OneElement a(params(g)), b(params(g));
    const double dt = kT / 50.0;
    for (int s = 0; s <= 300; ++s) {
      const double gamma = 1e-3 * std::sin(0.02 * s) + 5e-4;  // an arbitrary smooth history
      a.strain_to(0, 0, gamma, s == 0 ? 0.0 : dt);
      b.strain_to(gamma, -gamma, 0, s == 0 ? 0.0 : dt);
      const double rotated = 0.5 * (b.sxx() - b.syy());
      const double factor = g ? kG / g_iso : 1.0;
      EXPECT_NEAR(a.sxy(), factor * rotated, 1e-12 * kE2 * 1e-3) << "step " << s;
    }
  }
}

// The same relaxation through the soil solver: a homogeneous simple shear u_x = 2 eps y imposed
// on a (distorted) mesh and held, with evaluate_forces(t, dt) every dt = T/100, gives
// sxy(t) = 2 G eps psi(t)/E2 in every element to 0.5 % (checks that the solver hands the model
// the strain and the time step correctly).
TEST(Viscoelastic, SolverRelaxationUnderHeldShear) {
  StructuredMesh mesh = testing::distort(make_rectangular_mesh(1.0, 1.0, 5, 5, 0.0, 0.0), 0.2);
  SoilModel soil(std::move(mesh), std::make_unique<StandardLinearSolid>(params()),
                 testing::weightless(), testing::all_sides(BoundaryType::free));
  const double eps = 1e-4, dt = kT / 100.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    soil.nodes().ux[n] = 2.0 * eps * soil.mesh().y[n];
  double worst = 0.0;
  for (int s = 0; s <= 300; ++s) {
    soil.evaluate_forces(s * dt, s == 0 ? 0.0 : dt);
    const double exact = 2.0 * kG * eps * psi(s * dt) / kE2;
    for (std::size_t e = 0; e < soil.element_count(); ++e)
      worst = std::max(worst, std::abs(soil.sxy()[e] - exact) / exact);
  }
  EXPECT_LT(worst, 5e-3);
}

}  // namespace
}  // namespace wheelsoil
