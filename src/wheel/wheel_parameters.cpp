#include "wheel/wheel_parameters.hpp"

#include <stdexcept>

namespace wheelsoil {

WheelMotion parse_wheel_motion(const std::string& word) {
  if (word == "free") return WheelMotion::free;
  if (word == "towed") return WheelMotion::towed;
  if (word == "driven") return WheelMotion::driven;
  if (word == "torque") return WheelMotion::torque;
  if (word == "gear") return WheelMotion::gear;
  throw std::invalid_argument("expected one of free, towed, driven, torque, gear; found \"" + word + "\"");
}

const char* to_string(WheelMotion motion) {
  switch (motion) {
    case WheelMotion::free: return "free";
    case WheelMotion::towed: return "towed";
    case WheelMotion::driven: return "driven";
    case WheelMotion::torque: return "torque";
    case WheelMotion::gear: return "gear";
  }
  return "?";
}

}  // namespace wheelsoil
