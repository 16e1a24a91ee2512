// The stiffness form's hour-glass springs hold the energy booked as energy_hourglass (model.md
// 2.7.2): the work of the hour-glass forces goes into springs of stiffness k_hg, whose energy is
// (Qx^2 + Qy^2) / (2 k_hg), measured from the state at every kQualityEvery-th evaluation.
// Set-up: an elastic block of 4 x 4 square elements, weightless, free on every side, set moving in
// the hour-glass pattern (+v, -v, +v, -v over the nodes of each element, checkerboard), which only
// the hour-glass control resists. The spring is conservative: the booked energy and the stored one
// differ only by the central difference's discrete energy of an oscillator, ~ (w dt / 2) of the
// largest energy, which at safety 0.1 (w dt below 0.2 for the hour-glass mode, whose frequency is
// sqrt(s) = 0.32 of the highest) is under 10 %. Both kinematics; a small amplitude (strain 1e-4),
// where the updated-Lagrangian form is the small-strain one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

void check_booking(Kinematics kinematics) {
  SoilSettings settings = testing::weightless(2000.0);
  settings.kinematics = kinematics;
  settings.hourglass = HourglassControl::flanagan_belytschko;
  settings.hourglass_strength = 0.1;
  SoilModel soil(make_rectangular_mesh(1.0, 1.0, 5, 5, 0.0, 0.0), testing::elastic(1e7, 0.3), settings,
                 testing::all_sides(BoundaryType::free));
  ASSERT_TRUE(soil.hourglass_springs());
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) soil.nodes().vx[soil.mesh().node(i, j)] = ((i + j) % 2 ? -1.0 : 1.0) * 1e-4 * 70.0;
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{0.1, std::nullopt});
  integ->initialize(system, 0.0);
  double largest = 0.0, worst = 0.0;
  std::uint64_t seen = soil.quality_measurements();
  for (int step = 0; step < 4000; ++step) {
    integ->step(system);
    if (soil.quality_measurements() == seen) continue;
    seen = soil.quality_measurements();
    const double stored = soil.mesh_quality().hourglass_stored, booked = soil.energies().hourglass;
    largest = std::max(largest, stored);
    worst = std::max(worst, std::abs(stored - booked));
  }
  std::printf("  %s: largest stored %.4g J/m, largest |stored - booked| %.3g J/m\n",
              kinematics == Kinematics::small_strain ? "small strain" : "updated Lagrangian", largest, worst);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(worst, 0.1 * largest);
}

TEST(HourglassStored, TheSpringsHoldWhatIsBookedSmallStrain) { check_booking(Kinematics::small_strain); }
TEST(HourglassStored, TheSpringsHoldWhatIsBookedUpdatedLagrangian) { check_booking(Kinematics::updated_lagrangian); }

}  // namespace
}  // namespace wheelsoil
