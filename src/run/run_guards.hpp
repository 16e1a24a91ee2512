#pragma once
// Run guards (model.md 11): conditions that stop a run with a message naming the step, the time, the
// element or node, the likely cause and the remedy. Inverted elements are detected in the element
// kernel (InvertedElementError); the rest are checked here after each history step.
#include <optional>
#include <string>
#include <vector>

#include "solver/history_record.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

struct GuardLimits {
  // Kinetic plus strain energy above this multiple of the energy supplied (work of the external
  // forces plus the initial kinetic energy, at least energy_floor) means the solution is growing
  // without a physical source: an unstable time step.
  double energy_growth_factor = 10.0;
  double energy_floor = 1.0;  // J per unit width
  // A stable time step below this fraction of the initial one: an element is collapsing.
  double time_step_collapse = 1e-3;
  // Consecutive steps whose stick-slip iteration did not settle.
  int unsettled_contact_steps = 5;
  // A wheel whose sinkage exceeds this many radii (its diameter) has gone through the surface.
  double sinkage_ratio_through = 2.0;
};

class RunGuards {
 public:
  RunGuards(GuardLimits limits, double initial_stable_dt, double initial_kinetic)
      : limits_(limits), initial_stable_dt_(initial_stable_dt), initial_kinetic_(initial_kinetic) {}
  // The reason to stop, or nothing. `contacts`: every wheel's (none without a wheel).
  std::optional<std::string> check(long long step, const HistoryRecord& row, const SoilModel& soil,
                                   const Integrator& integrator,
                                   const std::vector<const SoilContactInterface*>& contacts);

 private:
  GuardLimits limits_;
  double initial_stable_dt_, initial_kinetic_;
  std::vector<int> unsettled_run_;  // per contact
  // The checks of one wheel's contact (the k-th).
  std::optional<std::string> check_contact(std::size_t k, long long step, const HistoryRecord& row,
                                           const SoilContactInterface& contact);
};

}  // namespace wheelsoil
