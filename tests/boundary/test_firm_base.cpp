// The firm base under a transmitting bottom (model.md 4.5): the bottom's dashpots in parallel with
// the local Winkler springs k_n = M/(H - D), k_t = G/(H - D) of the layer between the bottom (depth
// D) and a firm stratum at depth H.
//
// - (a) A sustained strip load comes to rest: the bottom's largest speed falls below 1 % of its peak.
//   Without the base (the source's pure dashpot) the block keeps sinking into its bottom at about
//   F / (rho c_d L): the same measure stays far above 1 %.
// - (b) Static settlement under a strip, roller sides: a domain of depth D on a base at H against a
//   domain of depth H with a fixed bottom, H = 2D and 4D. Under a load over the whole width the
//   column is in uniaxial strain and both settle q H / M exactly (the spring is the layer's exact
//   1-D stiffness): within 1 % (the discretisation is exact for uniform strain; what is left is the
//   residual motion at the end of the run). Under a strip as wide as a tire's contact the local
//   spring does not spread the load as the layer would: the ratio is printed (model.md 4.5 quotes
//   it, scripts/firm_base_checks.sh); the base must be softer than the layer it replaces and than
//   no layer at all (a fixed bottom at D).
// - (c) Reflection at normal incidence of a P pulse whose spectrum spans w_c = c_d/(H - D): a wave
//   u = A e^{i(wt - ky)} + B e^{i(wt + ky)} on the traction -rho c v - k u gives
//   R = B/A = -k / (k + 2 i rho c w), |R| = 1/sqrt(1 + 4 (w/w_c)^2) with k = M/(H - D) = rho c^2/(H - D).
//   Measured as the ratio of the spectra of the reflected and the incident pulse at a gauge, within
//   10 % (of |R|) where the incident spectrum holds at least 20 % of its peak (w up to 4.2 w_c, 13
//   elements a wavelength and more). Beyond it the pulse's weak content is of the order of what the
//   lumped-mass grid's dispersion and the time windows' cuts put there.
// - (d) Geostatic rest holds: the springs start unstretched, so the residual force keeps the soil
//   at rest (max |v| below 1e-8 m/s after 10 000 steps, as test_geostatic.cpp without the base).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "boundary/firm_base.hpp"
#include "material/standard_linear_solid.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

constexpr double kModulus = 1e7, kPoisson = 0.3, kDensity = 2000.0;

double constrained_modulus() {
  return kModulus * (1.0 - kPoisson) / ((1.0 + kPoisson) * (1.0 - 2.0 * kPoisson));
}

// Mean vertical displacement of the surface nodes whose x lies in [x0, x1].
double surface_settlement(const SoilModel& soil, double x0, double x1) {
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i <= soil.mesh().imax; ++i) {
    const std::size_t n = soil.mesh().node(i, 0);
    if (soil.mesh().x[n] >= x0 - 1e-9 && soil.mesh().x[n] <= x1 + 1e-9) sum += soil.nodes().uy[n], ++count;
  }
  return sum / count;
}

double bottom_speed(const SoilModel& soil) {
  double v = 0.0;
  for (int i = 0; i <= soil.mesh().imax; ++i) {
    const std::size_t n = soil.mesh().node(i, soil.mesh().jmax);
    v = std::max(v, std::hypot(soil.nodes().vx[n], soil.nodes().vy[n]));
  }
  return v;
}

struct StripCase {
  double width = 8.0;      // domain, m
  double depth = 1.0;      // domain, m
  double h = 0.1;          // element size, m
  double strip = 8.0;      // loaded width, centred, m
  double pressure = 1e3;   // Pa (strain 1e-4)
  BoundaryType bottom = BoundaryType::transmitting;
  BoundaryType sides = BoundaryType::roller;
  std::optional<double> base;
  double damping = 0.0;  // mass-proportional, 1/s
  double end_time = 1.0;
};

struct StripResult {
  double settlement;       // under the strip at the end, m
  double peak_bottom_speed, end_bottom_speed;  // m/s
};

StripResult strip_load(const StripCase& c) {
  BoundaryConditions bc;
  bc[BoundarySide::surface] = BoundaryType::free;
  bc[BoundarySide::bottom] = c.bottom;
  bc[BoundarySide::rear] = bc[BoundarySide::front] = c.sides;
  bc.transmitting = TransmittingForm::linear;
  bc.firm_base_depth = c.base;
  bc.surface_load.enabled = true;
  bc.surface_load.pressure = c.pressure;
  bc.surface_load.x_min = 0.5 * (c.width - c.strip);
  bc.surface_load.x_max = 0.5 * (c.width + c.strip);
  SoilSettings settings = testing::weightless(kDensity);
  settings.damping = c.damping;
  SoilModel soil(make_rectangular_mesh(c.width, c.depth, int(std::lround(c.width / c.h)) + 1,
                                       int(std::lround(c.depth / c.h)) + 1, 0.0, 0.0),
                 testing::elastic(kModulus, kPoisson), settings, bc);
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{0.5, std::nullopt});
  integ->initialize(system, 0.0);
  StripResult r{0.0, 0.0, 0.0};
  // The end speed: the largest over the last tenth of the run (not one instant of an oscillation).
  while (integ->time() < c.end_time) {
    integ->step(system);
    const double v = bottom_speed(soil);
    r.peak_bottom_speed = std::max(r.peak_bottom_speed, v);
    if (integ->time() > 0.9 * c.end_time) r.end_bottom_speed = std::max(r.end_bottom_speed, v);
  }
  r.settlement = surface_settlement(soil, bc.surface_load.x_min, bc.surface_load.x_max);
  return r;
}

// (a) A strip of 0.4 m (a tire's contact) on a 1 m deep, 8 m wide block with transmitting sides and
// bottom, undamped: 0.5 s is 40 transits of the depth at c_s = 44 m/s.
TEST(FirmBase, ASustainedStripLoadComesToRest) {
  StripCase c;
  c.strip = 0.4, c.sides = BoundaryType::transmitting, c.end_time = 0.5, c.pressure = 1e4;
  c.base = 3.0;
  const StripResult with = strip_load(c);
  c.base.reset();
  const StripResult without = strip_load(c);
  std::printf("  bottom speed at the end / peak: %.4f with a base at 3 m, %.3f without; settlement %.3g m "
              "and %.3g m\n",
              with.end_bottom_speed / with.peak_bottom_speed, without.end_bottom_speed / without.peak_bottom_speed,
              with.settlement, without.settlement);
  EXPECT_LT(with.end_bottom_speed, 0.01 * with.peak_bottom_speed);
  EXPECT_GT(without.end_bottom_speed, 0.1 * without.peak_bottom_speed);  // the drift the base removes
  EXPECT_GT(without.settlement, 2.0 * with.settlement);
}

// (b) Static settlement, damped to rest: c = 2 w_1 of the deepest column (w_1 = pi c_d / (2 H),
// fixed-free), so that 1.5 s is some 70 decay times of the slowest mode.
StripResult settled(double depth, double strip, BoundaryType bottom, std::optional<double> base, double deepest) {
  StripCase c;
  c.depth = depth, c.strip = strip, c.bottom = bottom, c.base = base;
  const double cd = std::sqrt(constrained_modulus() / kDensity);
  c.damping = 2.0 * std::numbers::pi * cd / (2.0 * deepest);
  c.end_time = 1.5;
  return strip_load(c);
}

TEST(FirmBase, StaticSettlementMatchesTheDeeperFixedDomain) {
  const double d = 1.0, q = 1e3;
  for (double factor : {2.0, 4.0}) {
    const double h = factor * d;
    // Uniform load: uniaxial strain, q H / M for both.
    const double exact = q * h / constrained_modulus();
    const StripResult wide_base = settled(d, 8.0, BoundaryType::transmitting, h, h);
    const StripResult wide_fixed = settled(h, 8.0, BoundaryType::fixed, std::nullopt, h);
    std::printf("  H = %.0f D, load over the whole width: base %.5g m, fixed at H %.5g m, q H / M %.5g m\n",
                factor, wide_base.settlement, wide_fixed.settlement, exact);
    EXPECT_NEAR(wide_base.settlement, exact, 0.01 * exact);
    EXPECT_NEAR(wide_fixed.settlement, exact, 0.01 * exact);
    // A 0.4 m strip (a tire's contact).
    const StripResult narrow_base = settled(d, 0.4, BoundaryType::transmitting, h, h);
    const StripResult narrow_fixed = settled(h, 0.4, BoundaryType::fixed, std::nullopt, h);
    const StripResult narrow_at_d = settled(d, 0.4, BoundaryType::fixed, std::nullopt, h);
    std::printf("  H = %.0f D, 0.4 m strip: base %.4g m, fixed at H %.4g m (ratio %.3f); fixed at D %.4g m\n",
                factor, narrow_base.settlement, narrow_fixed.settlement,
                narrow_base.settlement / narrow_fixed.settlement, narrow_at_d.settlement);
    // The local springs compress each column of the layer under the stress that reaches the bottom,
    // without the spreading the layer would give: softer than the layer, stiffer than no layer.
    EXPECT_GT(narrow_base.settlement, narrow_at_d.settlement);
    EXPECT_GE(narrow_base.settlement, narrow_fixed.settlement);
  }
}

// (c) A 1-D column (roller sides, two elements wide) 10 m deep with a Gaussian P pulse running down
// from y = 4 m (w = 0.3 m), the base 0.5 m below the bottom: w_c = 2 c_d per metre; the gauge at
// 7 m sees the incident pulse centred at 3 m / c_d and the echo at 9 m / c_d, the surface's echo of
// it not before 23 m / c_d.
TEST(FirmBase, ReflectionFollowsTheWinklerLaw) {
  const double depth = 10.0, h = 0.05, y0 = 4.0, w = 0.3, gauge = 7.0, layer = 0.5;
  BoundaryConditions bc;
  bc[BoundarySide::surface] = BoundaryType::free;
  bc[BoundarySide::bottom] = BoundaryType::transmitting;
  bc[BoundarySide::rear] = bc[BoundarySide::front] = BoundaryType::roller;
  bc.transmitting = TransmittingForm::linear;
  bc.firm_base_depth = depth + layer;
  SoilModel soil(make_rectangular_mesh(2.0 * h, depth, 3, int(std::lround(depth / h)) + 1, 0.0, 0.0),
                 testing::elastic(kModulus, kPoisson), testing::weightless(kDensity), bc);
  const double c = soil.dilatational_wave_speed(), amplitude = 1e-4 * c;
  auto& nodes = soil.nodes();
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double y = soil.mesh().y[n];
    nodes.vy[n] = amplitude * std::exp(-std::pow((y - y0) / w, 2));
    nodes.uy[n] = amplitude / c * 0.5 * std::sqrt(std::numbers::pi) * w * std::erfc((y - y0) / w);
  }
  const std::size_t probe = soil.mesh().node(1, int(std::lround(gauge / h)));
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{0.5, std::nullopt});
  integ->initialize(system, 0.0);
  const double split = 6.0 / c, end = 20.0 / c;
  std::vector<double> times, speeds;
  while (integ->time() < end) {
    integ->step(system);
    times.push_back(integ->time()), speeds.push_back(nodes.vy[probe]);
  }
  auto spectrum = [&](double omega, bool reflected) {
    std::complex<double> sum = 0.0;
    for (std::size_t k = 1; k < times.size(); ++k)
      if ((times[k] >= split) == reflected)
        sum += speeds[k] * std::exp(std::complex<double>(0.0, -omega * times[k])) * (times[k] - times[k - 1]);
    return std::abs(sum);
  };
  const double omega_c = c / layer, peak = spectrum(0.0, false);
  int checked = 0;
  for (double ratio = 0.1; ratio <= 6.0; ratio *= 1.25) {
    const double omega = ratio * omega_c, incident = spectrum(omega, false);
    if (incident < 0.2 * peak) continue;
    const double measured = spectrum(omega, true) / incident, law = 1.0 / std::sqrt(1.0 + 4.0 * ratio * ratio);
    std::printf("  w / w_c = %.3f: |R| = %.4f, law %.4f\n", ratio, measured, law);
    EXPECT_NEAR(measured, law, 0.1 * law) << "w / w_c = " << ratio;
    ++checked;
  }
  EXPECT_GE(checked, 10);  // the band spans the corner: from 0.1 to beyond 3 w_c
}

// (d) Soil A at rest under gravity on the default stratum, 3 m down.
TEST(FirmBase, GeostaticRestHolds) {
  SoilSettings settings;  // soil A density, gravity, geostatic stress
  BoundaryConditions bc;
  bc.firm_base_depth = kDefaultFirmBaseDepth;
  SoilModel soil(make_rectangular_mesh(3.658, 1.219, 21, 9, 0.0, 0.3),
                 std::make_unique<StandardLinearSolid>(StandardLinearSolidParameters{}), settings, bc);
  ASSERT_TRUE(soil.has_firm_base());
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  integ->initialize(system, 0.0);
  for (int s = 0; s < 10000; ++s) integ->step(system);
  double vmax = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    vmax = std::max(vmax, std::hypot(soil.nodes().vx[n], soil.nodes().vy[n]));
  EXPECT_LT(vmax, 1e-8);
}

// The stratum must lie below the bottom, and the springs need a transmitting bottom.
TEST(FirmBase, AStratumAboveTheBottomOrAFixedBottomIsRefused) {
  auto build = [](BoundaryType bottom, double base) {
    BoundaryConditions bc;
    bc[BoundarySide::bottom] = bottom;
    bc.firm_base_depth = base;
    SoilModel soil(make_rectangular_mesh(2.0, 1.0, 5, 3, 0.0, 0.0), testing::elastic(kModulus, kPoisson),
                   testing::weightless(), bc);
  };
  EXPECT_NO_THROW(build(BoundaryType::transmitting, 1.5));
  EXPECT_THROW(build(BoundaryType::transmitting, 1.0), std::invalid_argument);
  EXPECT_THROW(build(BoundaryType::fixed, 1.5), std::invalid_argument);
}

// The springs' stiffness and their force at uniform displacement: per unit length k u, the edge's
// nodes each carrying half.
TEST(FirmBase, EdgeSpringCarriesKTimesUOverItsLength) {
  const FirmBaseSpring s = firm_base_spring(0.0, 1.0, 0.2, 1.0, 0.0, 1.0, 3.0, 8e6, 2e6);
  EXPECT_DOUBLE_EQ(s.k_normal, 4e6);
  EXPECT_DOUBLE_EQ(s.k_tangential, 1e6);
  const EdgeForces f = firm_base_edge_forces(s, 1e-3, 2e-3, 1e-3, 2e-3);
  EXPECT_NEAR(f.f1y, -0.5 * 0.2 * 4e6 * 2e-3, 1e-9);
  EXPECT_NEAR(f.f2y, f.f1y, 1e-9);
  // Tangent t = (-n_y, n_x) = (-1, 0): u_t = -u_x, the force along t is -k_t u_t, i.e. -k_t u_x in x.
  EXPECT_NEAR(f.f1x, -0.5 * 0.2 * 1e6 * 1e-3, 1e-9);
}

}  // namespace
}  // namespace wheelsoil
