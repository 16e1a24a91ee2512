#pragma once
// A coupling acts between the soil and the bodies (the wheel-soil contact; later a strut between
// two bodies): it adds forces to soil nodes and sets the accelerations of the bodies it acts on.
// Couplings act in the order they were added to the system.
#include <limits>
#include <string>
#include <vector>

#include "solver/explicit_system.hpp"
#include "solver/history_record.hpp"
#include "solver/soil_model.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

class Coupling : public HistorySource {
 public:
  virtual std::string name() const = 0;
  // Called once the system's degrees of freedom are known: look up the blocks by name.
  virtual void bind(const DofLayout& layout) = 0;
  // Called after the soil forces are known (without the coupling forces): adds the coupling
  // forces to soil.nodes().fx/fy of nodes on the sides of the grid (the contact: the surface
  // row) and sets the accelerations of the bodies. An interior node's force is not read again
  // after the central difference's element pass, which makes its acceleration (SoilModel step
  // 1): a coupling that acts inside the soil needs the soil to leave that to step 5. v_before: the
  // velocities before the coming update v_new = v_before + kick_dt a, one array per DofBlock of
  // the system (positions from the layout given to bind).
  virtual void couple(SoilModel& soil, double t, double kick_dt,
                      const std::vector<const double*>& v_before) = 0;
  // Called after the velocity update (hour-glass correction done) with the updated velocities.
  virtual void after_velocity_update(SoilModel&, const std::vector<double*>&) {}
  // Stable time step of the coupling (a stiff spring), without safety factor, s.
  virtual double stable_time_step() const { return std::numeric_limits<double>::infinity(); }
  // The state that influences later steps, in a fixed order (checkpoints).
  virtual void visit(Archive& archive) = 0;
};

}  // namespace wheelsoil
