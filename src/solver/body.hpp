#pragma once
// A body of the system besides the soil (the rigid wheel; later a sprung mass, a tire ring): it
// owns its degrees of freedom, reports its history columns and its checkpoint state. Its
// accelerations are set by the couplings that act on it (the wheel-soil contact solves the rigid
// wheel's equations of motion together with the contact forces, docs/model.md 5.3).
#include <limits>
#include <string>
#include <vector>

#include "solver/explicit_system.hpp"
#include "solver/history_record.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

class Body : public HistorySource {
 public:
  // Unique in a system; its DofBlocks are named after it.
  virtual std::string name() const = 0;
  virtual std::vector<DofBlock> dof_blocks() = 0;
  // Kinetic energy with the evaluation velocities, J per unit width.
  virtual double kinetic_energy() const = 0;
  // Stable time step of the body's own dynamics (without safety factor), s.
  virtual double stable_time_step() const { return std::numeric_limits<double>::infinity(); }
  // The state that influences later steps, in a fixed order (checkpoints).
  virtual void visit(Archive& archive) = 0;
};

}  // namespace wheelsoil
