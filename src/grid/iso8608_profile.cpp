#include "grid/iso8608_profile.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace wheelsoil {

double iso8608_reference_density(char roughness_class) {
  if (roughness_class < 'A' || roughness_class > 'H')
    throw std::invalid_argument(std::string("an ISO 8608 class is a letter A to H, not '") + roughness_class + "'");
  return 16e-6 * std::pow(4.0, double(roughness_class - 'A'));
}

namespace {

// A fraction in (0, 1] from the raw 53 high bits of the engine (portable, never 0).
double fraction(std::mt19937_64& engine) {
  return (double(engine() >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace

Iso8608Profile::Iso8608Profile(char roughness_class, std::uint64_t seed, double x_from, double x_to,
                               double min_wavelength)
    : reference_density_(iso8608_reference_density(roughness_class)), x_from_(x_from) {
  if (!(x_to > x_from)) throw std::invalid_argument("an ISO 8608 profile needs x_to > x_from");
  if (!(min_wavelength > 0.0)) throw std::invalid_argument("an ISO 8608 profile needs a positive min_wavelength");
  dn_ = 1.0 / (x_to - x_from);
  const double highest = std::min(kIso8608HighestFrequency, 1.0 / min_wavelength);
  const long first = std::max(1L, long(std::ceil(kIso8608LowestFrequency / dn_ - 1e-9)));
  const long last = long(std::floor(highest / dn_ + 1e-9));
  if (last < first)
    throw std::invalid_argument("no wave of the ISO 8608 band fits: the stretch of " + std::to_string(x_to - x_from) +
                                " m holds waves down to " + std::to_string(dn_) + " cycle/m and the grid resolves " +
                                std::to_string(1.0 / min_wavelength) + " cycle/m");
  std::mt19937_64 engine(seed);
  for (long k = first; k <= last; ++k) {
    const double n = double(k) * dn_;
    const double sigma = std::sqrt(density(n) * dn_);
    // Box-Muller: two independent standard normals from two fractions.
    const double radius = std::sqrt(-2.0 * std::log(fraction(engine)));
    const double angle = 2.0 * std::numbers::pi * fraction(engine);
    n_.push_back(n);
    a_.push_back(sigma * radius * std::cos(angle));
    b_.push_back(sigma * radius * std::sin(angle));
  }
}

double Iso8608Profile::density(double n) const {
  const double r = n / kIso8608ReferenceFrequency;
  return reference_density_ / (r * r);
}

double Iso8608Profile::elevation(double x) const {
  double z = 0.0;
  for (std::size_t k = 0; k < n_.size(); ++k) {
    const double phase = 2.0 * std::numbers::pi * n_[k] * (x - x_from_);
    z += a_[k] * std::cos(phase) + b_[k] * std::sin(phase);
  }
  return z;
}

double Iso8608Profile::slope(double x) const {
  double d = 0.0;
  for (std::size_t k = 0; k < n_.size(); ++k) {
    const double w = 2.0 * std::numbers::pi * n_[k];
    const double phase = w * (x - x_from_);
    d += w * (-a_[k] * std::sin(phase) + b_[k] * std::cos(phase));
  }
  return d;
}

}  // namespace wheelsoil
