#pragma once
// The landing gear of one wheel (wheel.motion = "gear", docs/model.md 5.5): the sprung mass of its
// share of the aircraft and the oleo-pneumatic strut that joins it to the wheel, built in their
// state at touch-down.
#include <memory>

#include "gear/gear_parameters.hpp"
#include "gear/sprung_mass.hpp"
#include "gear/strut_coupling.hpp"
#include "wheel/rigid_wheel.hpp"

namespace wheelsoil {

struct LandingGear {
  std::unique_ptr<SprungMass> sprung;
  std::unique_ptr<StrutCoupling> strut;
};

// Both masses start at the wheel's touch-down velocity with the strut extended, at rest against its
// top-out stop under the flight load; sets the wheel's gear mode and its first axle force.
// `wheel_mass`: the whole tire's, kg. Throws std::invalid_argument for parameters the strut
// refuses.
LandingGear attach_landing_gear(RigidWheel& wheel, const GearParameters& gear, double wheel_mass, double gravity);

}  // namespace wheelsoil
