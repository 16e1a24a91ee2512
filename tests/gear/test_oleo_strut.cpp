// The oleo-pneumatic strut law (docs/model.md 5.5; NACA Report 1154): each term against its
// closed form. Tolerances are round-off (1e-14 relative) except the derivative check, whose
// central difference has a truncation error of order (h/V)^2 (1e-8 here).
#include <gtest/gtest.h>

#include <cmath>

#include "gear/oleo_strut.hpp"

namespace wheelsoil {
namespace {

StrutParameters strut() {
  StrutParameters p;
  p.stroke = 0.5;
  p.piston_area = 0.01154;
  p.air_pressure = 4.4e6;
  p.air_volume = 7.29e-3;
  p.polytropic_exponent = 1.1;
  p.orifice_area = 191e-6;
  p.discharge_coefficient = 0.69;
  p.oil_density = 800.0;
  p.end_stop_stiffness = 1e8;
  return p;
}

TEST(OleoStrut, FullyExtendedAtRestItPushesWithItsPreload) {
  const OleoStrut s(strut());
  const StrutForce f = s.force(0.0, 0.0);
  EXPECT_DOUBLE_EQ(f.air, 0.01154 * 4.4e6);
  EXPECT_EQ(f.orifice, 0.0);
  EXPECT_EQ(f.stop, 0.0);
  EXPECT_DOUBLE_EQ(s.preload(), 0.01154 * 4.4e6);
}

TEST(OleoStrut, AirSpringIsPolytropic) {
  const StrutParameters p = strut();
  const OleoStrut s(p);
  for (double x : {0.1, 0.25, 0.45}) {
    const double expected = p.piston_area * p.air_pressure *
                            std::pow(p.air_volume / (p.air_volume - p.piston_area * x), p.polytropic_exponent);
    EXPECT_NEAR(s.force(x, 0.0).air, expected, 1e-14 * expected);
  }
}

TEST(OleoStrut, OrificeForceIsQuadraticAndOpposesTheMotion) {
  const StrutParameters p = strut();
  const OleoStrut s(p);
  const double c = p.oil_density * std::pow(p.piston_area, 3) /
                   (2.0 * p.discharge_coefficient * p.discharge_coefficient * p.orifice_area * p.orifice_area);
  EXPECT_NEAR(s.force(0.2, 3.0).orifice, 9.0 * c, 1e-14 * 9.0 * c);    // compression: resists
  EXPECT_NEAR(s.force(0.2, -2.0).orifice, -4.0 * c, 1e-14 * 4.0 * c);  // extension: resists
  EXPECT_NEAR(s.damping(3.0), 6.0 * c, 1e-14 * 6.0 * c);               // dF/ds_dot
  // A hydraulic area other than the piston's enters as its cube.
  StrutParameters q = p;
  q.hydraulic_area = 0.5 * p.piston_area;
  EXPECT_NEAR(OleoStrut(q).force(0.2, 3.0).orifice, 9.0 * c / 8.0, 1e-14 * 9.0 * c);
}

TEST(OleoStrut, StopsHoldTheStrokeInsideItsRange) {
  const StrutParameters p = strut();
  const OleoStrut s(p);
  // Top-out: the extended strut carries tension; the force is continuous at s = 0.
  EXPECT_NEAR(s.force(-1e-4, 0.0).total(), s.preload() - 1e4, 1e-9);
  EXPECT_NEAR(s.force(-1e-12, 0.0).total(), s.preload(), 1e-3);
  // Bottoming: the air force of the full stroke plus the stop.
  const double full = s.force(p.stroke, 0.0).air;
  EXPECT_NEAR(s.force(p.stroke + 1e-3, 0.0).total(), full + 1e5, 1e-9 * full);
  EXPECT_EQ(s.stiffness(-0.01), p.end_stop_stiffness);
  EXPECT_EQ(s.stiffness(p.stroke + 0.01), p.end_stop_stiffness);
}

TEST(OleoStrut, StiffnessIsTheDerivativeOfTheAirForce) {
  const OleoStrut s(strut());
  for (double x : {0.05, 0.3}) {
    const double h = 1e-6;
    const double numeric = (s.force(x + h, 0.0).air - s.force(x - h, 0.0).air) / (2.0 * h);
    EXPECT_NEAR(s.stiffness(x), numeric, 1e-7 * numeric);
  }
}

TEST(OleoStrut, RefusesAnAirVolumeTheStrokeWouldExhaust) {
  StrutParameters p = strut();
  p.air_volume = p.piston_area * p.stroke;
  EXPECT_THROW(OleoStrut{p}, std::invalid_argument);
}

}  // namespace
}  // namespace wheelsoil
