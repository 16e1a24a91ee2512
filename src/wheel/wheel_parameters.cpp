#include "wheel/wheel_parameters.hpp"

#include <stdexcept>

namespace wheelsoil {

const ChoiceWords<WheelMotion>& wheel_motion_words() {
  static const ChoiceWords<WheelMotion> words{{"free", WheelMotion::free},
                                              {"towed", WheelMotion::towed},
                                              {"driven", WheelMotion::driven},
                                              {"torque", WheelMotion::torque},
                                              {"gear", WheelMotion::gear}};
  return words;
}


}  // namespace wheelsoil
