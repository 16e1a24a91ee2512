// The random surface of [domain.surface] type = "iso8608" (grid/iso8608_profile.hpp, model.md
// 6.4): the displacement spectral density G_d(n) = G_d(0.1) (n / 0.1)^-2 of the ISO 8608 classes.
//  - The classes: G_d(0.1) = 16e-6 m^3 for A and four times more a class (256e-6 for C); a seed
//    gives the same profile, bit for bit; another seed another one.
//  - The statistics: each harmonic's power (a^2 + b^2)/2 over G_d(n) dn is a chi-square of two
//    degrees of freedom over 2: mean 1, standard deviation 1. Over 40 seeds of 25 harmonics the
//    mean of 1000 of them has a standard deviation of 1/sqrt(1000) = 0.032 (0.045 for each half
//    of the band, which checks the slope w = 2): asserted within 4 of those.
//  - The meshed surface carries the profile: the surface nodes lie on the curve at the grid's
//    uniform x (10 cm here), and trapezoids over N uniform samples of a period are exact for the
//    harmonics below N/2 (8 or more samples a wave), so the Fourier coefficients of the nodes'
//    elevations are the profile's to round-off: asserted within 1e-9 of each harmonic's rms
//    amplitude sqrt(G_d dn).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "grid/iso8608_profile.hpp"
#include "run/simulation.hpp"

namespace wheelsoil {
namespace {

TEST(Iso8608Profile, ClassesAndSeeds) {
  EXPECT_DOUBLE_EQ(iso8608_reference_density('A'), 16e-6);
  EXPECT_DOUBLE_EQ(iso8608_reference_density('C'), 256e-6);
  EXPECT_DOUBLE_EQ(iso8608_reference_density('H'), 262144e-6);
  EXPECT_THROW(iso8608_reference_density('I'), std::invalid_argument);
  const Iso8608Profile a('C', 7, 0.0, 20.0, 0.8), b('C', 7, 0.0, 20.0, 0.8), c('C', 8, 0.0, 20.0, 0.8);
  EXPECT_EQ(a.cosine_coefficients(), b.cosine_coefficients());
  EXPECT_EQ(a.sine_coefficients(), b.sine_coefficients());
  EXPECT_NE(a.cosine_coefficients(), c.cosine_coefficients());
  // The band: 1/20 m (the stretch's longest wave, above 0.011) to 1/0.8 m.
  EXPECT_DOUBLE_EQ(a.frequencies().front(), 0.05);
  EXPECT_NEAR(a.frequencies().back(), 1.25, 1e-12);
  EXPECT_EQ(a.frequencies().size(), 25u);
}

TEST(Iso8608Profile, HarmonicPowersHaveTheClassDensity) {
  double sum = 0.0, low = 0.0, high = 0.0;
  int count = 0, lows = 0, highs = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Iso8608Profile p('C', seed, 0.0, 20.0, 0.8);
    for (std::size_t k = 0; k < p.frequencies().size(); ++k) {
      const double a = p.cosine_coefficients()[k], b = p.sine_coefficients()[k];
      const double ratio = 0.5 * (a * a + b * b) / (p.density(p.frequencies()[k]) * p.frequency_step());
      sum += ratio, ++count;
      (k < p.frequencies().size() / 2 ? low : high) += ratio;
      ++(k < p.frequencies().size() / 2 ? lows : highs);
    }
  }
  EXPECT_NEAR(sum / count, 1.0, 4.0 / std::sqrt(double(count)));
  EXPECT_NEAR(low / lows, 1.0, 4.0 / std::sqrt(double(lows)));
  EXPECT_NEAR(high / highs, 1.0, 4.0 / std::sqrt(double(highs)));
}

// A 20 m strip of class C, 10 cm elements (the shortest wave 0.8 m), seed `seed`.
std::string strip(int seed) {
  return R"(
[domain]
length = 20.0
depth = 2.0
nodes_x = 201
nodes_y = 5
packing_y = 0.0
[domain.surface]
type = "iso8608"
from = [0.0, 0.0]
to = [20.0, 0.0]
class = "C"
seed = )" + std::to_string(seed) + R"(
[boundaries]
firm_base_depth = 3.0
[wheel]
enabled = false
)";
}

TEST(Iso8608Profile, TheMeshedSurfaceCarriesTheProfile) {
  for (int seed : {3, 11}) {
    const Simulation sim(parse_scenario(strip(seed), "iso8608.toml"));
    const StructuredMesh& mesh = sim.soil().mesh();
    const Iso8608Profile p('C', std::uint64_t(seed), 0.0, 20.0, 8.0 * 0.1);
    for (std::size_t k = 0; k < p.frequencies().size(); ++k) {
      const double w = 2.0 * std::numbers::pi * p.frequencies()[k];
      double a = 0.0, b = 0.0;
      for (int i = 0; i < mesh.imax; ++i) {
        const std::size_t n0 = mesh.node(i, 0), n1 = mesh.node(i + 1, 0);
        const double x0 = mesh.x[n0], x1 = mesh.x[n1], z0 = -mesh.y[n0], z1 = -mesh.y[n1];
        a += 0.5 * (z0 * std::cos(w * x0) + z1 * std::cos(w * x1)) * (x1 - x0);
        b += 0.5 * (z0 * std::sin(w * x0) + z1 * std::sin(w * x1)) * (x1 - x0);
      }
      a *= 2.0 / 20.0, b *= 2.0 / 20.0;
      const double rms = std::sqrt(p.density(p.frequencies()[k]) * p.frequency_step());
      EXPECT_NEAR(a, p.cosine_coefficients()[k], 1e-9 * rms) << "seed " << seed << ", n = " << p.frequencies()[k];
      EXPECT_NEAR(b, p.sine_coefficients()[k], 1e-9 * rms) << "seed " << seed << ", n = " << p.frequencies()[k];
    }
  }
}

}  // namespace
}  // namespace wheelsoil
