// Runs with an ALE soil (solver.mesh_motion = "ale", model.md 2.10): the keys and their refusals,
// the Lagrangian limit, checkpoints across remaps, thread counts, and the towed tire on plastic
// soil A that a Lagrangian mesh cannot carry.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {
namespace {

const std::string kTowed = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/plastic-speed-sweep.toml";

// The towed tire of the plastic speed sweep at 30 m/s (omega = v / r), without files.
std::vector<std::string> towed_at_30(std::vector<std::string> more = {}) {
  std::vector<std::string> o{"wheel.speed=30", "wheel.omega=81.45", "output.vtk=false", "output.figures=false"};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

std::string state_of(Simulation& sim) {
  ArchiveWriter w;
  Archive a(w);
  sim.visit(a);
  return w.bytes();
}

// The tag of the first record of two archives (ArchiveWriter's layout: u32 tag length, tag, u64
// length, bytes) whose bytes differ.
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t pos = 0;
  for (int index = 0; pos + 4 <= a.size() && pos + 4 <= b.size(); ++index) {
    std::uint32_t tag_len = 0;
    std::uint64_t len = 0;
    std::memcpy(&tag_len, a.data() + pos, 4);
    const std::string tag = a.substr(pos + 4, tag_len);
    std::memcpy(&len, a.data() + pos + 4 + tag_len, 8);
    const std::size_t head = 4 + tag_len + 8;
    if (a.compare(pos, head + len, b, pos, head + len) != 0) return "record " + std::to_string(index) + " " + tag;
    pos += head + len;
  }
  return a.size() == b.size() ? "none" : "the lengths";
}

std::string refusal(const std::vector<std::string>& overrides) {
  try {
    load_scenario(kTowed, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AleRun, KeysThatCannotWorkWithAnAleSoilAreRefused) {
  const std::string small = refusal({"solver.mesh_motion=\"ale\"", "solver.kinematics=\"small-strain\""});
  EXPECT_NE(small.find("updated-lagrangian"), std::string::npos) << small;
  EXPECT_NE(small.find("mesh_motion"), std::string::npos) << small;
  const std::string pc = refusal({"solver.mesh_motion=\"ale\"", "solver.integrator=\"predictor-corrector\""});
  EXPECT_NE(pc.find("central-difference"), std::string::npos) << pc;
  const std::string stray = refusal({"solver.ale.every=5"});
  EXPECT_NE(stray.find("read only with solver.mesh_motion = \"ale\""), std::string::npos) << stray;
  const std::string unknown = refusal({"solver.mesh_motion=\"ale\"", "solver.ale.evry=5"});
  EXPECT_NE(unknown.find("evry"), std::string::npos) << unknown;
}

// With no remap (every = 0, both triggers off) an ALE run is the Lagrangian run, bit for bit.
TEST(AleRun, WithoutRemapsAnAleRunIsTheLagrangianRunBitForBit) {
  Simulation lagrangian(load_scenario(kTowed, towed_at_30()));
  Simulation ale(load_scenario(kTowed, towed_at_30({"solver.mesh_motion=\"ale\"", "solver.ale.every=0",
                                                    "solver.ale.trigger_move=0", "solver.ale.trigger_angle=0"})));
  for (int s = 0; s < 60; ++s) lagrangian.step(), ale.step();
  ASSERT_EQ(ale.ale_record()->remaps, 0u);
  for (auto [a, b] : {std::pair{&lagrangian.soil().nodes().ux, &ale.soil().nodes().ux},
                      {&lagrangian.soil().nodes().vy, &ale.soil().nodes().vy}})
    EXPECT_TRUE(*a == *b);
  EXPECT_TRUE(lagrangian.soil().sxx() == ale.soil().sxx());
  EXPECT_EQ(lagrangian.wheel()->y(), ale.wheel()->y());
}

// A checkpoint written between remaps, read into a new simulation, continues to the same state
// bit for bit as the run that was not interrupted.
TEST(AleRun, RestartAcrossRemapsIsBitIdentical) {
  const Scenario scenario = load_scenario(kTowed, towed_at_30({"solver.mesh_motion=\"ale\""}));
  Simulation whole(scenario), first(scenario);
  for (int s = 0; s < 45; ++s) first.step();
  ASSERT_GT(first.ale_record()->remaps, 3u);
  const std::string saved = state_of(first);
  Simulation second(scenario);
  ArchiveReader r(saved);
  Archive a(r);
  second.visit(a);
  for (int s = 0; s < 90; ++s) whole.step();
  for (int s = 0; s < 45; ++s) second.step();
  EXPECT_GT(whole.ale_record()->remaps, first.ale_record()->remaps);
  const std::string uninterrupted = state_of(whole), restarted = state_of(second);
  EXPECT_TRUE(uninterrupted == restarted) << first_difference(uninterrupted, restarted);
}

// The remap runs on one thread in element order; the element and node passes it feeds are the
// same for any thread count (Determinism.*): a mesh above the parallel threshold (refine 3:
// 240 x 27 elements) gives the same state on 1 and 2 threads.
TEST(AleRun, ResultsDoNotDependOnTheThreadCount) {
  const Scenario scenario = load_scenario(kTowed, towed_at_30({"solver.mesh_motion=\"ale\"", "domain.refine=3"}));
  const int threads = omp_get_max_threads();
  std::string state[2];
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    Simulation sim(scenario);
    for (int s = 0; s < 40; ++s) sim.step();
    EXPECT_GT(sim.ale_record()->remaps, 2u);
    state[t - 1] = state_of(sim);
  }
  omp_set_num_threads(threads);
  EXPECT_TRUE(state[0] == state[1]);
}

// The case a Lagrangian mesh cannot carry (docs/large-deformation.md): plastic soil A, the towed
// 29 x 11.0-10 tire at 30 m/s over 3 m. The Lagrangian run inverts an element of the top row
// within a tenth of the travel; the ALE run completes with every corner above 15 deg, and its
// energy balance closes to round-off with what the remaps took booked in energy_remap.
TEST(AleRun, ThePlasticRutAt30MetresPerSecondIsCarried) {
  Simulation lagrangian(load_scenario(kTowed, towed_at_30({"solver.end_time=0.1"})));
  EXPECT_THROW(lagrangian.run_until(0.1), InvertedElementError);
  Simulation ale(load_scenario(kTowed, towed_at_30({"solver.end_time=0.1", "solver.mesh_motion=\"ale\""})));
  double smallest = 90.0;
  while (!ale.stop_reason()) {
    ale.step();
    smallest = std::min(smallest, ale.soil().mesh_quality().min_corner_angle_deg);
  }
  EXPECT_GT(smallest, 15.0);
  const HistoryRecord row = ale.history_record();
  EXPECT_GT(row.value("energy_remap"), 0.0);
  EXPECT_GT(row.value("sinkage"), 0.02);
}

}  // namespace
}  // namespace wheelsoil
