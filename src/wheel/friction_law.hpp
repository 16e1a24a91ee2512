#pragma once
// The friction law of a contact interface: the slip strength of a contact node, the limit of its
// tangential force p_t when it slips (docs/model.md 5.3):
//   |p_t| <= strength(v_s) l_i + mu p_n ,
// with l_i the contact length the node carries, p_n its normal force and v_s its slip velocity.
// A new law is one new file implementing this interface and registering itself, with its
// [contact] keys and a factory, in the friction law registry:
//   const FrictionLawRegistrar registrar{{.info = {...}, .make = ...}};
#include <memory>
#include <string>

#include "parameters/component_registry.hpp"
#include "wheel/wheel_parameters.hpp"

namespace wheelsoil {

class FrictionLaw {
 public:
  virtual ~FrictionLaw() = default;
  virtual std::string name() const = 0;
  // mu of the Coulomb part of the slip limit, -.
  virtual double friction_coefficient() const = 0;
  // Slip strength per unit contact length at the slip velocity v_s (m/s), Pa.
  virtual double strength(double slip_velocity) const = 0;
};

// The registry of the friction laws, by the name `contact.law` gives.
using FrictionLawRegistration = FactoryRegistration<FrictionLaw>;
using FrictionLawRegistry = Registry<FrictionLawRegistration>;
using FrictionLawRegistrar = Registrar<FrictionLawRegistration>;

inline const FrictionLawRegistry& friction_laws() {
  return FrictionLawRegistry::instance();
}

// The law the contact parameters name. Throws std::invalid_argument for an unknown law.
std::unique_ptr<FrictionLaw> make_friction_law(const ContactParameters& contact);

}  // namespace wheelsoil
