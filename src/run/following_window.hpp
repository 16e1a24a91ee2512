#pragma once
// A soil domain that follows the wheel over a runway (domain.follow_wheel, model.md 2.11): after
// each step, while the front of the leading contact patch is closer than domain.window_lead to
// the window's front, the window shifts by one column (SoilModel::shift_window, and every
// contact's per-node state with it); a column of undisturbed soil enters from the column mesher
// (mesh/column_mesher.hpp), and the surface node that leaves at the rear is kept for surface.csv.
// The run ends when the first wheel has travelled domain.runway_length.
#include <optional>
#include <string>
#include <vector>

#include "mesh/column_mesher.hpp"
#include "mesh/surface_profile.hpp"
#include "run/ale_remapper.hpp"
#include "solver/soil_model.hpp"
#include "solver/state_archive.hpp"
#include "wheel/soil_contact_interface.hpp"

namespace wheelsoil {

class FollowingWindow {
 public:
  // `runway_length`, `lead`: domain.runway_length and domain.window_lead (m). Reserves the
  // record of every column the run can shift out; prepares the soil's shifts.
  FollowingWindow(ColumnMesher mesher, SoilModel& soil, double runway_length, double lead);
  // The undisturbed surface of the whole runway (every column the window can reach), for the
  // wheels' sinkage and touch-down.
  const SurfaceProfile& runway() const { return runway_; }
  // Shifts the window while `leading_x` (the front of the leading contact patch, or of a wheel in
  // flight its lowest point, m) is closer than the lead to its front, and while the rear-most
  // node of a contact patch, `trailing_node`, stays inside (a window too short for its wheels
  // stops at its rear end instead); the shifts made. vx, vy: the integrator's carried velocities
  // of the soil (null when it carries none). No allocation.
  // `ale`: the remaps of an ALE soil, whose mesh motion shifts with it (null for a Lagrangian one).
  int after_step(SoilModel& soil, double leading_x, int trailing_node, const std::vector<SoilContactInterface*>& contacts,
                 double* vx, double* vy, AleRemapper* ale);
  // One shift now (a caller's, or a test's); false when the runway has no column left.
  bool shift(SoilModel& soil, const std::vector<SoilContactInterface*>& contacts, double* vx, double* vy,
             AleRemapper* ale);
  // Why the run ends: the first wheel's `travel` (m) covers the runway, or the window cannot
  // shift further; nothing while it can go on.
  std::optional<std::string> stop_reason(double travel) const;
  // The surface nodes that left the window, in the order they left (runway order).
  const std::vector<SoilModel::DepartedSurfaceNode>& departed() const { return departed_; }
  long long shifts() const { return (long long)departed_.size(); }
  double lead() const { return lead_; }
  void visit(Archive& a) { a.array("window.departed", departed_, true); }

 private:
  ColumnMesher mesher_;
  double runway_length_, lead_;
  long long capacity_;  // the shifts the runway has columns for
  SurfaceProfile runway_;
  std::vector<SoilModel::DepartedSurfaceNode> departed_;
  std::vector<double> column_x_, column_y_;
};

}  // namespace wheelsoil
