// The soil system as the integrator sees it: named degrees-of-freedom blocks, any number of
// bodies and couplings, the stable time step of every part, and history columns from the parts
// that exist.
//  - Blocks are found by name; a coupling that asks for a block the system does not have is a
//    programming error, reported with the name (std::logic_error).
//  - The stable time step of the system is the smallest of its parts': a coupling that reports
//    a step below the soil's sets the integrator's step (exactly: a minimum, no arithmetic).
//  - A soil-only history record has exactly the soil's columns; a body's columns go into their
//    sections (state first, kinetic energies after ke_soil), and its kinetic energy enters the
//    energy balance (energy_residual), with no other change to it.
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "material/linear_elastic.hpp"
#include "mesh/structured_mesh.hpp"
#include "output/history.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"

namespace wheelsoil {
namespace {

SoilModel elastic_block() {
  return SoilModel(make_rectangular_mesh(1.0, 0.5, 9, 5, 0.0, 0.0),
                   std::make_unique<LinearElastic>(LinearElasticParameters{1e7, 0.3}), SoilSettings{},
                   BoundaryConditions{});
}

// A point mass that moves freely (its coupling sets no acceleration): one block "probe mass".
class PointMass final : public Body {
 public:
  std::string name() const override { return "probe mass"; }
  std::vector<DofBlock> dof_blocks() override { return {{name(), d_.data(), v_.data(), a_.data(), 2}}; }
  double kinetic_energy() const override { return 0.5 * mass_ * (v_[0] * v_[0] + v_[1] * v_[1]); }
  void add_history(HistorySection section, HistoryRecord& r) const override {
    if (section == HistorySection::state) r.add("x_probe", d_[0]);
    if (section == HistorySection::kinetic) r.add("ke_probe", kinetic_energy(), ColumnRole::kinetic);
  }
  void visit(Archive& a) override { a.value("probe.d", d_), a.value("probe.v", v_); }
  std::array<double, 2> d_{0.0, 0.0}, v_{3.0, 4.0}, a_{0.0, 0.0};
  double mass_ = 2.0;
};

// A coupling that acts through no force but limits the time step, and records where its blocks are.
class StiffLink final : public Coupling {
 public:
  explicit StiffLink(std::string block) : block_(std::move(block)) {}
  std::string name() const override { return "stiff link"; }
  void bind(const DofLayout& layout) override { index_ = layout.index(block_); }
  void couple(SoilModel&, double, double, const std::vector<const double*>&) override {}
  double stable_time_step() const override { return 1e-7; }
  void add_history(HistorySection, HistoryRecord&) const override {}
  void visit(Archive&) override {}
  std::string block_;
  std::size_t index_ = 99;
};

TEST(SoilSystem, BlocksAreNamedAndLookedUpByName) {
  SoilModel soil = elastic_block();
  PointMass mass;
  StiffLink link("probe mass");
  SoilSystem system(soil);
  system.add_body(mass);
  system.add_coupling(link);
  const std::vector<DofBlock> blocks = system.dof_blocks();
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].name, "soil.x");
  EXPECT_EQ(blocks[1].name, "soil.y");
  EXPECT_EQ(blocks[2].name, "probe mass");
  EXPECT_EQ(blocks[2].size, 2u);
  EXPECT_EQ(link.index_, 2u);  // bound by name when the blocks were laid out
  EXPECT_EQ(system.layout().index("soil.y"), 1u);
  EXPECT_FALSE(system.layout().has("wheel"));

  StiffLink lost("wheel");
  SoilSystem other(soil);
  other.add_coupling(lost);
  try {
    other.dof_blocks();
    FAIL() << "a coupling bound to a missing block must be refused";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'wheel'"), std::string::npos) << e.what();
  }
}

TEST(SoilSystem, StableTimeStepIsTheSmallestOfItsParts) {
  SoilModel soil = elastic_block();
  SoilSystem alone(soil);
  auto integrator = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  integrator->initialize(alone, 0.0);
  const double soil_dt = integrator->stable_dt();
  ASSERT_GT(soil_dt, 1e-7);  // c_d ~ 100 m/s on 0.11 m cells: ~1e-3 s

  SoilModel soil2 = elastic_block();
  PointMass mass;
  StiffLink link("probe mass");
  SoilSystem coupled(soil2);
  coupled.add_body(mass);
  coupled.add_coupling(link);
  auto integrator2 = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  integrator2->initialize(coupled, 0.0);
  EXPECT_EQ(integrator2->stable_dt(), 1e-7);
  EXPECT_EQ(integrator2->next_dt(), 0.5 * 1e-7);  // the default safety 0.5
  integrator2->step(coupled);
  EXPECT_DOUBLE_EQ(mass.d_[0], 3.0 * 0.5e-7);  // the body's block moves with the integrator
}

// Two bodies of one name would have their velocities exchanged by the couplings that look them
// up: a system refuses them when it lays out its blocks.
TEST(SoilSystem, TwoBodiesOfOneNameAreRefused) {
  SoilModel soil = elastic_block();
  PointMass a, b;
  SoilSystem system(soil);
  system.add_body(a);
  system.add_body(b);
  EXPECT_THROW((void)DofLayout(system.dof_blocks()), std::logic_error);
}

// The soil of SoilSettings' defaults (the Flanagan-Belytschko stiffness form: its springs' columns
// follow energy_hourglass), alone and with a body.
TEST(SoilSystem, HistoryColumnsComeFromThePartsThatExist) {
  SoilModel soil = elastic_block();
  SoilSystem alone(soil);
  alone.dof_blocks();
  const HistoryRecord bare = make_history_record(0.0, alone);
  EXPECT_EQ(history_header(bare),
            "time,ke_soil,strain_energy,stored_elastic_energy,work_external,energy_boundary,energy_damping,"
            "energy_hourglass,hourglass_spring_energy,hourglass_dissipated_energy");

  PointMass mass;
  SoilSystem with_body(soil);
  with_body.add_body(mass);
  with_body.dof_blocks();
  const HistoryRecord r = make_history_record(0.0, with_body);
  EXPECT_EQ(history_header(r),
            "time,x_probe,ke_soil,ke_probe,strain_energy,stored_elastic_energy,work_external,energy_boundary,"
            "energy_damping,"
            "energy_hourglass,hourglass_spring_energy,hourglass_dissipated_energy");
  EXPECT_EQ(r.value("ke_probe"), 25.0);  // 1/2 2 kg (3^2 + 4^2) (m/s)^2
  // The body's kinetic energy is accounted for in the balance, and nothing else changes.
  EXPECT_NEAR(r.energy_residual(100.0), bare.energy_residual(100.0) - 25.0, 1e-12);
  EXPECT_TRUE(std::isnan(bare.value("ke_probe")));
}

}  // namespace
}  // namespace wheelsoil
