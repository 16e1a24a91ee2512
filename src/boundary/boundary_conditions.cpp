#include "boundary/boundary_conditions.hpp"

#include <stdexcept>

namespace wheelsoil {

const char* boundary_side_name(BoundarySide side) {
  switch (side) {
    case BoundarySide::surface: return "surface";
    case BoundarySide::bottom: return "bottom";
    case BoundarySide::rear: return "rear";
    case BoundarySide::front: return "front";
  }
  return "?";
}

BoundaryType parse_boundary_type(const std::string& word) {
  if (word == "free") return BoundaryType::free;
  if (word == "fixed") return BoundaryType::fixed;
  if (word == "roller") return BoundaryType::roller;
  if (word == "transmitting") return BoundaryType::transmitting;
  throw std::invalid_argument("expected one of free, fixed, roller, transmitting; found \"" + word + "\"");
}

TransmittingForm parse_transmitting_form(const std::string& word) {
  if (word == "linear") return TransmittingForm::linear;
  if (word == "second-order") return TransmittingForm::second_order;
  if (word == "exact") return TransmittingForm::exact;
  throw std::invalid_argument("expected one of second-order, exact, linear; found \"" + word + "\"");
}

const char* to_string(BoundaryType type) {
  switch (type) {
    case BoundaryType::free: return "free";
    case BoundaryType::fixed: return "fixed";
    case BoundaryType::roller: return "roller";
    case BoundaryType::transmitting: return "transmitting";
  }
  return "?";
}

const char* to_string(TransmittingForm form) {
  switch (form) {
    case TransmittingForm::linear: return "linear";
    case TransmittingForm::second_order: return "second-order";
    case TransmittingForm::exact: return "exact";
  }
  return "?";
}

}  // namespace wheelsoil
