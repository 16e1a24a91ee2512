#include "run/following_window.hpp"

#include <cmath>

namespace wheelsoil {

namespace {
// The shifts a run can make: the first wheel's travel over the runway plus a window length, by
// which a leading wheel of several may be ahead of it, in columns.
long long shift_capacity(const ColumnMesher& m, double runway_length) {
  return (long long)std::ceil((runway_length + m.x(m.imax())) / m.spacing()) + 1;
}
}  // namespace

FollowingWindow::FollowingWindow(ColumnMesher mesher, SoilModel& soil, double runway_length, double lead)
    : mesher_(std::move(mesher)),
      runway_length_(runway_length),
      lead_(lead),
      capacity_(shift_capacity(mesher_, runway_length)),
      runway_(mesher_.runway(mesher_.imax() + capacity_)),
      column_x_(std::size_t(mesher_.jmax() + 1)),
      column_y_(std::size_t(mesher_.jmax() + 1)) {
  departed_.reserve(std::size_t(capacity_));
  soil.prepare_window_shifts();
}

int FollowingWindow::after_step(SoilModel& soil, double leading_x, int trailing_node,
                                const std::vector<SoilContactInterface*>& contacts, double* vx, double* vy,
                                AleRemapper* ale) {
  const StructuredMesh& mesh = soil.mesh();
  int made = 0;
  while (soil.x(mesh.node(mesh.imax, 0)) - leading_x < lead_ && trailing_node - made > 1 &&
         shift(soil, contacts, vx, vy, ale))
    ++made;
  return made;
}

bool FollowingWindow::shift(SoilModel& soil, const std::vector<SoilContactInterface*>& contacts, double* vx,
                            double* vy, AleRemapper* ale) {
  if (shifts() >= capacity_) return false;
  mesher_.column(soil.mesh().imax + shifts() + 1, column_x_.data(), column_y_.data());
  departed_.push_back(soil.shift_window(column_x_.data(), column_y_.data(), vx, vy));
  for (SoilContactInterface* c : contacts) c->shift_window();
  if (ale) ale->shift_window(soil);
  return true;
}

std::optional<std::string> FollowingWindow::stop_reason(double travel) const {
  if (travel >= runway_length_)
    return "the wheel travelled the runway (domain.runway_length = " + std::to_string(runway_length_) + " m)";
  if (shifts() >= capacity_) return "the window reached the end of the runway's columns";
  return std::nullopt;
}

}  // namespace wheelsoil
