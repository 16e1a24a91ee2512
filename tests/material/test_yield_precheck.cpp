// The yield pre-check of the elasto-plastic soils (model.md 3.3, PlasticState::return_block):
// `surely_elastic` may only skip a trial stress that the return mapping itself finds elastic,
// so that skipping it changes no bit. Checked on random plane-strain tensors and on tensors put
// on the surface and then moved by up to 3e-12 of the stress scale each way: across the return's
// own round-off bound (1e-12 of the scale) and the half of it the pre-check keeps (the two
// compute the principal values by different roundings, a few 1e-16 of the scale apart), so a
// pre-check bound at or above the return's would be caught. For Mohr-Coulomb with and without friction and cut-off and for
// Drucker-Prager with and without a cut-off. And the pre-check is useful: a trial well inside
// the surface (half its strength) is recognised as elastic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "material/drucker_prager_return.hpp"
#include "material/mohr_coulomb_return.hpp"
#include "material/principal_stress.hpp"
#include "material/yield_surface_keys.hpp"

namespace wheelsoil {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kC = 10e3;
const IsotropicModuli kModuli = isotropic_moduli(20e6, 0.3);

template <class Return>
bool map_is_elastic(const Return& r, const PlaneTensor& a) {
  const SortedPrincipal p = sorted_principal(a, principal_frame(a));
  return r.map(p.s).region == ReturnRegion::elastic;
}

// The tensor a scaled about its mean so that the surface's yield function (on sorted principal
// values) is zero: bisection on the deviator's scale, to 1e-15 of it.
template <class Return>
PlaneTensor on_the_surface(const Return& r, const PlaneTensor& a) {
  const double m = (a.xx + a.yy + a.zz) / 3.0;
  auto at = [&](double k) { return PlaneTensor{m + k * (a.xx - m), m + k * (a.yy - m), k * a.xy, m + k * (a.zz - m)}; };
  auto f = [&](double k) {
    const PlaneTensor t = at(k);
    const SortedPrincipal p = sorted_principal(t, principal_frame(t));
    return r.yield_function(p.s);
  };
  double lo = 0.0, hi = 1.0;
  if (f(lo) > 0.0) return a;  // the mean alone is outside (beyond the apex or the cut-off)
  while (f(hi) <= 0.0) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) (f(0.5 * (lo + hi)) <= 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return at(0.5 * (lo + hi));
}

template <class Return>
void check_never_skips_a_yielding_trial(const Return& r, const char* name) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-30.0 * kC, 5.0 * kC), jitter(-3e-12, 3e-12);
  int skipped = 0, near = 0;
  for (int n = 0; n < 20000; ++n) {
    PlaneTensor a{u(rng), u(rng), 0.3 * u(rng), u(rng)};
    if (n % 2) {  // on the surface, then moved by up to 3e-12 of the scale each way
      a = on_the_surface(r, a);
      const double scale = std::max({std::abs(a.xx), std::abs(a.yy), std::abs(a.zz), kC});
      a.xx += jitter(rng) * scale, a.yy += jitter(rng) * scale, a.zz += jitter(rng) * scale;
      ++near;
    }
    if (!r.surely_elastic(a)) continue;
    ++skipped;
    ASSERT_TRUE(map_is_elastic(r, a)) << name << ": skipped a trial the return moves: " << a.xx << " " << a.yy << " "
                                      << a.xy << " " << a.zz;
  }
  EXPECT_GT(skipped, 1000) << name;  // it does skip, on both sides of the sample
  EXPECT_EQ(near, 10000);
}

TEST(YieldPrecheck, MohrCoulombNeverSkipsAYieldingTrial) {
  check_never_skips_a_yielding_trial(MohrCoulombReturn({kC, 0.0, 0.0, 1e300}, kModuli), "tresca");
  check_never_skips_a_yielding_trial(MohrCoulombReturn({kC, 30 * kDeg, 10 * kDeg, 1e300}, kModuli), "mc 30");
  check_never_skips_a_yielding_trial(MohrCoulombReturn({kC, 30 * kDeg, 30 * kDeg, 0.5 * kC}, kModuli), "mc cut-off");
}

TEST(YieldPrecheck, DruckerPragerNeverSkipsAYieldingTrial) {
  check_never_skips_a_yielding_trial(DruckerPragerReturn({kC, 0.0, 0.0, 1e300}, DruckerPragerMatch::plane_strain, kModuli),
                                     "von mises");
  check_never_skips_a_yielding_trial(
      DruckerPragerReturn({kC, 25 * kDeg, 5 * kDeg, 1e300}, DruckerPragerMatch::outer, kModuli), "dp 25");
  check_never_skips_a_yielding_trial(
      DruckerPragerReturn({kC, 25 * kDeg, 25 * kDeg, 0.3 * kC}, DruckerPragerMatch::inner, kModuli), "dp cut-off");
}

// A geostatic-like state at half the strength: a mean of -20 kPa and a deviator of c / 2.
TEST(YieldPrecheck, ATrialWellInsideIsRecognised) {
  const PlaneTensor a{-20e3 + 0.5 * kC, -20e3 - 0.5 * kC, 0.0, -20e3};
  EXPECT_TRUE(MohrCoulombReturn({kC, 0.0, 0.0, 1e300}, kModuli).surely_elastic(a));
  EXPECT_TRUE(DruckerPragerReturn({kC, 0.0, 0.0, 1e300}, DruckerPragerMatch::plane_strain, kModuli).surely_elastic(a));
}

}  // namespace
}  // namespace wheelsoil
