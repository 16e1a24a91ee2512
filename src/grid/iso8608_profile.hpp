#pragma once
// A random road profile with the displacement spectral density of ISO 8608 (Mechanical vibration
// - Road surface profiles - Reporting of measured data, 1995/2016): G_d(n) = G_d(n0) (n / n0)^-w,
// n0 = 0.1 cycle/m, waviness w = 2, with G_d(n0) the geometric mean of the roughness class, A
// (16e-6 m^3) to H (262144e-6 m^3), each class four times the one before.
//
// The profile z(x) (m, up positive) over [x_from, x_to] is the Gaussian process
//   z(x) = sum_k a_k cos(2 pi n_k (x - x_from)) + b_k sin(2 pi n_k (x - x_from)),
//   n_k = k / (x_to - x_from),  a_k, b_k independent N(0, G_d(n_k) dn),  dn = 1 / (x_to - x_from),
// over the harmonics of the stretch inside the standard's band (0.011 to 2.83 cycle/m) and below
// 1 / min_wavelength, the shortest wave the grid resolves. Each harmonic's power (a_k^2 + b_k^2)/2
// has the mean G_d(n_k) dn (a chi-square of two degrees of freedom). The numbers come from
// std::mt19937_64 seeded with `seed`, made Gaussian by Box-Muller on its raw 53-bit fractions,
// so that a seed gives the same profile on every platform.
#include <cstdint>
#include <vector>

namespace wheelsoil {

inline constexpr double kIso8608ReferenceFrequency = 0.1;  // n0, cycle/m
inline constexpr double kIso8608LowestFrequency = 0.011;   // cycle/m, the band of the classes
inline constexpr double kIso8608HighestFrequency = 2.83;   // cycle/m
// The shortest wave a grid resolves, in elements, where a scenario names no min_wavelength: the
// surface's straight elements between nodes miss a sine's crest by 1 - cos(pi / N) of its
// amplitude, 7.6 % with N = 8 (13 % with 6).
inline constexpr double kElementsPerShortestWave = 8.0;

// G_d(n0) of a class 'A'..'H', m^3; throws std::invalid_argument for another letter.
double iso8608_reference_density(char roughness_class);

class Iso8608Profile {
 public:
  Iso8608Profile() = default;
  // Throws std::invalid_argument for x_to <= x_from, a min_wavelength that is not positive, or a
  // stretch and cut that leave no harmonic in the band.
  Iso8608Profile(char roughness_class, std::uint64_t seed, double x_from, double x_to, double min_wavelength);

  double elevation(double x) const;  // z(x), m, up positive
  double slope(double x) const;      // dz/dx
  // The harmonics: n_k (cycle/m) and their coefficients.
  const std::vector<double>& frequencies() const { return n_; }
  const std::vector<double>& cosine_coefficients() const { return a_; }
  const std::vector<double>& sine_coefficients() const { return b_; }
  // G_d(n), m^3.
  double density(double n) const;
  double frequency_step() const { return dn_; }

 private:
  double reference_density_ = 0.0, x_from_ = 0.0, dn_ = 0.0;
  std::vector<double> n_, a_, b_;
};

}  // namespace wheelsoil
