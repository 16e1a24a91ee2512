#include "boundary/boundary_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelsoil {

namespace {

using BoundaryTypeRegistrar = Registrar<BoundaryTypeRegistration>;
using TransmittingFormRegistrar = Registrar<TransmittingFormRegistration>;

const BoundaryTypeRegistrar free_side{
    {.info = {.name = "free",
              .doc = "zero traction; the surface may carry a surface load (model.md 4.2)"},
     .type = BoundaryType::free}};
const BoundaryTypeRegistrar fixed_side{
    {.info = {.name = "fixed", .doc = "both displacement components zero (model.md 4.3)"},
     .type = BoundaryType::fixed}};
const BoundaryTypeRegistrar roller_side{
    {.info = {.name = "roller",
              .doc = "normal velocity zero, tangential velocity free, on a side along x or y (an inclined roller side is refused; model.md 4.3)"},
     .type = BoundaryType::roller}};
const BoundaryTypeRegistrar transmitting_side{
    {.info = {.name = "transmitting",
              .doc = "non-reflecting viscous boundary, in the form `boundaries.transmitting` "
                     "names (model.md 4.4)"},
     .type = BoundaryType::transmitting}};

const TransmittingFormRegistrar second_order_form{
    {.info = {.name = "second-order",
              .doc = "sigma_n = -rho c_d v_n - rho v_n^2, the thesis's choice"},
     .form = TransmittingForm::second_order}};
const TransmittingFormRegistrar exact_form{
    {.info = {.name = "exact", .doc = "sigma_n = -rho c_d v_n / (1 - v_n/c_d)"},
     .form = TransmittingForm::exact}};
const TransmittingFormRegistrar linear_form{
    {.info = {.name = "linear", .doc = "sigma_n = -rho c_d v_n (Lysmer & Kuhlemeyer 1969)"},
     .form = TransmittingForm::linear}};

}  // namespace

double SurfaceLoad::pressure_at(double t) const {
  if (!enabled) return 0.0;
  if (history.empty()) return t >= t_start && t < t_end ? pressure : 0.0;
  // `!(t > ...)`: a NaN time takes the first value rather than a segment that does not exist.
  if (!(t > history.front()[0])) return history.front()[1];
  if (t >= history.back()[0]) return history.back()[1];
  // The segment [t_k, t_k+1) that holds t: t_k+1 is the first point after t.
  const auto next =
      std::upper_bound(history.begin(), history.end(), t,
                       [](double time, const auto& point) { return time < point[0]; });
  const auto& [t0, p0] = *(next - 1);
  const auto& [t1, p1] = *next;
  // std::lerp is exact at both ends of the segment (p0 at t0).
  return std::lerp(p0, p1, (t - t0) / (t1 - t0));
}

const char* boundary_side_name(BoundarySide side) {
  switch (side) {
    case BoundarySide::surface:
      return "surface";
    case BoundarySide::bottom:
      return "bottom";
    case BoundarySide::rear:
      return "rear";
    case BoundarySide::front:
      return "front";
  }
  return "?";
}

BoundaryType parse_boundary_type(const std::string& word) {
  return boundary_types().at(word, "boundary type").type;
}

TransmittingForm parse_transmitting_form(const std::string& word) {
  return transmitting_forms().at(word, "transmitting boundary form").form;
}

const char* to_string(BoundaryType type) {
  for (const auto& [name, entry] : boundary_types().entries())
    if (entry.type == type) return name.c_str();
  return "?";
}

const char* to_string(TransmittingForm form) {
  for (const auto& [name, entry] : transmitting_forms().entries())
    if (entry.form == form) return name.c_str();
  return "?";
}

}  // namespace wheelsoil
