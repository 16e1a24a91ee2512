// Energy balance of the reference landing (SPEC 8, 12): the history's energy terms close,
//   work_external + ke(0) = ke_soil + ke_wheel + strain_energy + energy_boundary
//                           + energy_damping + energy_friction + energy_impact + energy_hourglass,
// measured by HistoryRow::energy_residual(ke(0)) relative to the energy supplied
// work_external + ke(0) (the same quantity as summary.json results.energy_balance_error).
// The landing (default scenario, shortened to 0.03 s: touch-down, spin-up, the drag peak) has
// everything in it: transmitting boundaries, the viscoelastic soil, geostatic stress with the
// residual force, slip during spin-up, nodes entering and leaving contact.
//
// Why it does not close exactly, and the bounds used (measured values in the assertions):
//  - the history's kinetic energies use the integer-step velocities, which central difference
//    extrapolates with the previous acceleration, v^{n+1} = v^{n+1/2} + (dt/2) a^n (3.25). In a
//    step in which the velocity-level contact removes a relative velocity u in one step (touch-
//    down, a node entering contact) the acceleration is O(u/dt), and the extrapolation is off by
//    O(u/2) for one step, independently of dt: the light wheel (m_w = 11 kg/m, 10^4 J/m of
//    kinetic energy) then shows a few per cent too much kinetic energy for a step. Observed:
//    residual 4.2 % in the second step, 3.6 % and 3.3 % with safety 0.25 and 0.125 (not an error
//    that converges away), back to 1-1.5 % a step later. So the closure at the end of the run
//    (what summary.json reports) and its time average are held to the 2 %, the
//    single-step peak to 5 %.
//  - outside those steps the energies are trapezoidal sums of O(dt) accuracy; the end residual
//    falls with the step, 0.86 %, 0.40 %, 0.37 % at safety 0.5, 0.25, 0.125.
//  - hour-glass control `none`: the balance at the end is tighter, 0.31 % (0.21 % at safety
//    0.25), the mean 0.9 %; the peak is the same artefact, at the entry of
//    the third contact node (5.9 %). With Last-Harkness
//    the control removes 2300 J/m (17 % of the supplied energy) from this coarse mesh and books
//    it as energy_hourglass; part of that is smooth motion, not hour-glass modes (see
//    test_conservation.cpp), and it disturbs the contact nodes, whose normal velocity the
//    after-velocity-update impulses restore (energy_impact): both terms are first order in dt,
//    hence the larger residual.
//  - not covered here: with integrator newmark-explicit the same landing leaves 4.6 % (6.3 %,
//    5.8 % at safety 0.25, 0.125) unaccounted at the end: the wheel books the interface work
//    (friction, impact, constraint) over kick_dt = gamma dt with the velocities of the corrector
//    only, while with Newmark a contact force acts over a full step (its predictor half in the
//    next step is not booked); energy_friction comes out at 60 % of the central-difference value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "output/history.hpp"
#include "test_wheel_helpers.hpp"

namespace wheelsoil {
namespace {

struct EnergyResult {
  double end_error = 0.0, max_error = 0.0;  // relative to the energy supplied
  HistoryRow last;
  double supplied = 0.0;
  double t_max = 0.0;
  double mean_error = 0.0;  // time average over the rows
  int rows = 0;
};

EnergyResult run(const std::vector<std::string>& overrides) {
  testing::WheelRig rig(testing::wheel_scenario(overrides));
  HistoryRow row = make_history_row(rig.time(), *rig.soil, rig.wheel.get());
  const double ke0 = row.ke_soil + row.ke_wheel;
  EnergyResult r;
  while (!rig.done()) {
    rig.step();
    row = make_history_row(rig.time(), *rig.soil, rig.wheel.get());
    const double supplied = row.work_external + ke0;
    const double e = std::abs(row.energy_residual(ke0)) / supplied;
    // Over the first steps the supplied energy is the initial kinetic energy; the relative
    // residual is meaningful throughout.
    if (e > r.max_error) r.t_max = rig.time();
    r.max_error = std::max(r.max_error, e);
    r.mean_error += e;
    ++r.rows;
    r.end_error = e;
    r.supplied = supplied;
  }
  r.last = row;
  r.mean_error /= std::max(r.rows, 1);
  const HistoryRow& h = row;
  std::printf("  t = %.3f s: supplied %.1f J/m (ke0 %.1f, work %.1f); ke soil %.1f, wheel %.1f, strain %.1f, "
              "boundary %.1f, friction %.1f, impact %.1f, hourglass %.1f; residual %.3g (end) %.3g (mean) %.3g (max at %.5f s)\n",
              h.time, r.supplied, ke0, h.work_external, h.ke_soil, h.ke_wheel, h.strain_energy, h.energy_boundary,
              h.energy_friction, h.energy_impact, h.energy_hourglass, r.end_error, r.mean_error, r.max_error, r.t_max);
  return r;
}

TEST(WheelEnergy, ReferenceLandingBalanceClosesWithinTwoPercent) {
  const EnergyResult r = run({"solver.end_time=0.03"});
  EXPECT_LT(r.end_error, 0.02);   // measured 0.86 %
  EXPECT_LT(r.mean_error, 0.02);  // measured 1.3 %
  EXPECT_LT(r.max_error, 0.05);   // measured 4.2 %, in the step after touch-down (see above)
  // The landing did happen: the wheel lost kinetic energy to the soil and to friction.
  EXPECT_GT(r.last.n_contact, 0);
  EXPECT_GT(r.last.energy_friction, 0.01 * r.supplied);
  EXPECT_GT(r.last.strain_energy + r.last.ke_soil + r.last.energy_boundary, 0.05 * r.supplied);
}

TEST(WheelEnergy, ReferenceLandingBalanceWithoutHourglassControl) {
  const EnergyResult r = run({"solver.end_time=0.03", "solver.hourglass=none"});
  EXPECT_EQ(r.last.energy_hourglass, 0.0);
  EXPECT_LT(r.end_error, 0.01);   // measured 0.31 %
  EXPECT_LT(r.max_error, 0.08);   // measured 5.9 %, at the entry of the third contact node
}

}  // namespace
}  // namespace wheelsoil
