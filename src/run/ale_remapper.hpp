#pragma once
// When and how a run remaps its ALE soil (model.md 2.10): every `every` steps, or at once when the
// mesh's smallest corner angle falls below the trigger; the mesh motion of
// solver/ale_mesh_motion.hpp (the ends of edges the wheel holds stay), then the soil's remap
// (SoilModel::remap_to) with the integrator's velocities. Keeps what the remaps did for the
// summary.
#include <cstdint>
#include <vector>

#include "solver/ale_mesh_motion.hpp"
#include "solver/soil_model.hpp"
#include "solver/state_archive.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

struct AleRecord {
  std::uint64_t remaps = 0;
  std::uint64_t triggered = 0;          // of them, by the corner-angle trigger
  std::uint64_t returned_to_yield = 0;  // element stresses returned to the yield surface, summed
  double max_courant = 0.0;             // the largest swept area over its element's area
};

class AleRemapper {
 public:
  AleRemapper(const SoilModel& soil, AleSettings settings);
  // After step `steps` of the run: the remap when one is due. `contacts`: every wheel's (none
  // without a wheel).
  // `vx`, `vy`: the integrator's carried velocities of the soil (Integrator::carried_velocities).
  void after_step(long long steps, SoilModel& soil, const std::vector<const SoilContactInterface*>& contacts,
                  double* vx, double* vy);
  const AleRecord& record() const { return record_; }
  // The soil of a window that follows the wheel shifted by one column (model.md 2.11).
  void shift_window(const SoilModel& soil) { motion_.shift_window(soil.mesh()); }
  void visit(Archive& a) {  // checkpoints
    a.value("ale.record", record_);
    a.value("ale.quality_seen", quality_seen_);
    motion_.visit(a);
  }

 private:
  AleMeshMotion motion_;
  std::vector<SurfaceNodeRule> rules_;
  std::vector<double> x_, y_;
  std::uint64_t quality_seen_ = 0;
  AleRecord record_;
};

}  // namespace wheelsoil
