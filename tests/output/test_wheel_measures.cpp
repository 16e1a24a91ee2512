// What a user reads of a wheel's run, defined once (model.md 10.1, output/wheel_measures.hpp).
//  - The centred moving mean of a linear series is the series itself (the trapezoidal rule is
//    exact for it): the filtered peak of v = a t is a (t_last - w/2), at t_last - w/2.
//  - A rectangular pulse of height H lasting d < w: the raw peak is H, the filtered one H d / w
//    (the pulse's whole impulse inside one window), to round-off when the pulse's edges are samples.
//  - The mean drag ratio of rows with drag = 0.4 P_y after a start-up is 0.4 exactly; the window
//    starts 10 ms after the first contact. The touch-down vertical impulse of a constant force is
//    that force times the duration, and the ramp from the row before the contact; the touch-down
//    impulse is the drag's over 5 ms.
//  - The touch-down vertical impulse of the reference landing (the free 10 lb wheel under 9300 lbf) is the
//    wheel's momentum balance in y from the first contact to the arrest: with y down,
//    m dv/dt = P_y + m g - F_v, so int F_v dt = m (v_0 - v_1) + (P_y + m g) T. The discrete
//    update takes each step's force over the step (central difference); the trapezoidal rule over
//    the rows differs from that by at most half a step's impulse at each end: within one step's
//    largest F_v dt.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "output/wheel_measures.hpp"
#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

TEST(WheelMeasures, TheMovingMeanOfALineIsTheLine) {
  std::vector<double> t, v;
  for (int k = 0; k <= 100; ++k) t.push_back(1e-4 * k), v.push_back(3.0 * 1e-4 * k);
  const auto peak = filtered_peak(t, v, nullptr, 0.005);
  ASSERT_TRUE(peak.has_value());
  EXPECT_NEAR(peak->time, 0.01 - 0.0025, 1e-12);
  EXPECT_NEAR(peak->value, 3.0 * (0.01 - 0.0025), 1e-12);
}

TEST(WheelMeasures, AShortPulseIsSpreadOverTheWindow) {
  // Height 2 from 4 ms to 5 ms (ramps of 1e-5 s at its edges), sampled every 1e-5 s over 20 ms.
  std::vector<double> t, v;
  for (int k = 0; k <= 2000; ++k) {
    const double tk = 1e-5 * k;
    t.push_back(tk);
    v.push_back(k >= 400 && k <= 500 ? 2.0 : 0.0);
  }
  const auto peak = filtered_peak(t, v, nullptr, 0.005);
  ASSERT_TRUE(peak.has_value());
  const double impulse = 2.0 * (0.001 + 1e-5);  // the trapezoids of the ramps add half a sample each side
  EXPECT_NEAR(peak->value, impulse / 0.005, 1e-9);
}

HistoryRecord row(double t, int contact, double drag, double vertical, double vy) {
  HistoryRecord r;
  r.clear(t);
  r.add("vy_w", vy);
  r.add("drag", drag);
  r.add("vertical_force", vertical);
  r.add_integer("n_contact", contact);
  r.add("hourglass_load_share", contact ? 0.25 : HistoryRecord::nan);
  return r;
}

TEST(WheelMeasures, TheMeanDragRatioIsTheRatioOfTheIntegralsAfterTheDelay) {
  const double load = 1e4;
  WheelMeasures m(load, 0.0, 0.4);
  // In flight until 2 ms, then a start-up of 5 ms at drag = load (outside the window), then 0.4 load.
  for (int k = 0; k <= 400; ++k) {
    const double t = 1e-4 * k;
    const int contact = t >= 0.002 ? 1 : 0;
    const double drag = t < 0.002 ? 0.0 : t < 0.007 ? load : 0.4 * load;
    m.add(row(t, contact, drag, contact ? load : 0.0, t < 0.02 ? 1.0 : -0.1));
  }
  nlohmann::json r;
  m.add_results(r);
  EXPECT_NEAR(r["mean_drag_window"][0].get<double>(), 0.012, 1e-15);
  EXPECT_NEAR(r["mean_drag_ratio"].get<double>(), 0.4, 1e-12);
  // A quarter of the load on the hour-glass forces at every row in contact: 0.25, mean and peak.
  EXPECT_NEAR(r["mean_hourglass_load_share"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(r["peak_hourglass_load_share_filtered"].get<double>(), 0.25, 1e-12);
  EXPECT_NE(hourglass_load_warning(r).find("carry 25 % of the wheel's load"), std::string::npos);  // above 10 %
  // The touch-down: from 2 ms to the first row with vy <= 0 (20 ms) at a vertical force `load`,
  // and the ramp from the row before the contact (zero force) to it, half a row's interval.
  const double impulse = load * (0.018 + 0.5e-4);
  EXPECT_NEAR(r["touchdown_duration"].get<double>(), 0.018, 1e-12);
  EXPECT_NEAR(r["touchdown_vertical_impulse"].get<double>(), impulse, 1e-9);
  EXPECT_NEAR(r["touchdown_vertical_impulse_total"].get<double>(), 0.4 * impulse, 1e-9);
  // The drag's impulse over the first 5 ms after the contact (at 2 ms): drag = load up to the last
  // row interval, which ramps to 0.4 load at 7 ms (the trapezoid of the rows).
  EXPECT_NEAR(r["touchdown_impulse"].get<double>(), load * (0.0049 + 0.5 * (1.0 + 0.4) * 1e-4), 1e-9);
}

TEST(WheelMeasures, TheTouchdownImpulseIsTheWheelsMomentumBalance) {
  Simulation sim(parse_scenario("", "landing.toml"));
  const double width = sim.wheel()->width();
  const double mass = sim.scenario().wheels.front().wheel.mass / width, g = sim.soil().settings().gravity;
  const double load = sim.wheel()->load_y_per_width();
  WheelMeasures m(load, 0.0, width);
  double v0 = 0.0, v1 = 0.0, t0 = -1.0, t1 = -1.0, largest_step_impulse = 0.0, previous_t = 0.0;
  m.add(sim.history_record());
  while (!sim.stop_reason() && t1 < 0.0) {
    sim.step();
    const HistoryRecord h = sim.history_record();
    m.add(h);
    largest_step_impulse = std::max(largest_step_impulse, std::abs(h.value("vertical_force")) * (h.time() - previous_t));
    previous_t = h.time();
    if (t0 < 0.0 && h.value("n_contact") > 0) t0 = h.time(), v0 = h.value("vy_w");
    if (t0 >= 0.0 && t1 < 0.0 && h.time() > t0 && h.value("vy_w") <= 0.0) t1 = h.time(), v1 = h.value("vy_w");
  }
  ASSERT_GT(t1, 0.0) << "the wheel did not stop descending";
  nlohmann::json r;
  m.add_results(r);
  const double impulse = r["touchdown_vertical_impulse"].get<double>();
  const double balance = mass * (v0 - v1) + (load + mass * g) * (t1 - t0);
  std::printf("  touch-down %.4g s: impulse %.6g N s/m, momentum balance %.6g N s/m, one step's impulse %.3g\n",
              t1 - t0, impulse, balance, largest_step_impulse);
  EXPECT_NEAR(impulse, balance, largest_step_impulse);
}

}  // namespace
}  // namespace wheelsoil
