// The end-of-domain rule (model.md 8) looks at where the wheel touches the soil, not at its
// bounding box:
//  - a reference landing touching down 0.46 m before the front end, less than its radius
//    (0.584 m), runs until the front-most contact node is the last surface node, and stops there
//    with that reason, before its end time;
//  - a wheel larger than the block runs to its end time while its patch is inside
//    (tests/wheel/test_wheel_hertz.cpp, a 0.5 m wheel on a 0.8 m block).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

TEST(DomainEnd, LandingStopsWhenItsContactPatchReachesTheFrontEnd) {
  // 12 ft = 3.6576 m of soil, 45 grid lines: the last surface node is i = 44.
  Simulation sim(
      parse_scenario("", "domain_end.toml",
                     {"wheel.touchdown_x=3.2", "solver.end_time=0.05", "output.figures=false"}));
  const double front = sim.scenario().domain.length;
  ASSERT_GT(sim.wheel()->x() + sim.wheel()->radius(),
            front);  // the rim hangs over the end from t = 0
  sim.run_until(sim.scenario().solver.end_time);
  ASSERT_TRUE(sim.stop_reason().has_value());
  EXPECT_EQ(
      sim.stop_reason()->rfind("the wheel's contact patch reached the front end of the domain", 0),
      0u)
      << *sim.stop_reason();
  EXPECT_LT(sim.time(), sim.scenario().solver.end_time);
  EXPECT_GT(sim.steps(), 10);  // at 41 m/s the 0.46 m take about 11 ms, dozens of steps of ~2e-4 s
  const auto& patch = sim.contact()->contact_nodes();
  ASSERT_FALSE(patch.empty());
  const auto front_node = std::max_element(patch.begin(), patch.end(),
                                           [](const auto& a, const auto& b) { return a.i < b.i; });
  EXPECT_EQ(front_node->i, 44);
  // The lowest point is still over the soil: behind the front end, by less than the radius (the
  // patch reaches ahead of the lowest point by sqrt(2 r z), a fraction of r for a sinkage z << r).
  EXPECT_LT(sim.wheel()->x(), front);
  EXPECT_GT(sim.wheel()->x(), front - sim.wheel()->radius());
}

}  // namespace
}  // namespace wheelsoil
