#include "material/yield_surface_keys.hpp"

#include <cstdio>
#include <numbers>
#include <string>

namespace wheelsoil {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
std::string degrees(double rad) {
  char text[32];
  std::snprintf(text, sizeof text, "%g deg", rad / kDeg);
  return text;
}
}  // namespace

std::vector<ParameterKey> isotropic_elastic_keys() {
  return {{.name = "E",
           .dimension = dimensions::pressure,
           .fallback = kSoilAYoungsModulus,
           .range = Range::positive(),
           .doc = "Young's modulus E (soil A's E2, 1600 psi)"},
          {.name = "poisson",
           .fallback = kSoilAPoisson,
           .range = Range{-1.0, 0.5, false, false},
           .doc = "Poisson's ratio nu"}};
}

std::vector<ParameterKey> yield_surface_keys() {
  namespace D = dimensions;
  return {{.name = "cohesion",
           .dimension = D::pressure,
           .fallback = kSoilAUndrainedStrength,
           .range = Range::non_negative(),
           .doc = "cohesion c (soil A undrained: cone index 80 psi / 15); > 0 when friction_angle = 0"},
          {.name = "friction_angle",
           .dimension = D::angle,
           .fallback = 0.0,
           .range = Range{0.0, 0.5 * std::numbers::pi, true, false},
           .doc = "friction angle phi (0: Tresca)",
           .plain_unit = "deg",
           .plain_factor = kDeg},
          {.name = "dilation_angle",
           .dimension = D::angle,
           .fallback = 0.0,
           .range = Range{0.0, 0.5 * std::numbers::pi, true, false},
           .doc = "dilation angle psi, at most friction_angle (0: no volume change in plastic flow; "
                  "= friction_angle: associated flow)",
           .plain_unit = "deg",
           .plain_factor = kDeg},
          {.name = "tension_cutoff",
           .dimension = D::pressure,
           .fallback = 0.0,
           .range = Range::non_negative(),
           .doc = "largest tensile stress T (mohr-coulomb: principal; drucker-prager: mean); "
                  "\"apex\": the apex of the cone, no cut-off",
           .words = {"apex"},
           .default_word = "apex"}};
}

IsotropicModuli isotropic_moduli(double e, double nu) {
  return {e / (3.0 * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu))};
}

MohrCoulombSurface read_yield_surface(const ParameterValues& v) {
  MohrCoulombSurface s;
  s.cohesion = v.number("cohesion");
  s.friction_angle = v.number("friction_angle");
  s.dilation_angle = v.number("dilation_angle");
  s.tension_cutoff = v.is_word("tension_cutoff", "apex") ? 1e300 : v.number("tension_cutoff");
  if (s.dilation_angle > s.friction_angle)
    throw ParameterError("dilation_angle",
                         "at most friction_angle (" + degrees(s.friction_angle) +
                             "; a larger one would let plastic flow create energy)",
                         degrees(s.dilation_angle));
  if (s.friction_angle == 0.0 && !(s.cohesion > 0.0))
    throw ParameterError("cohesion", "> 0 when friction_angle = 0 (a soil with no strength)",
                         "0 Pa");
  return s;
}

}  // namespace wheelsoil
