#pragma once
// The body that a wheel-soil contact holds (model.md 5.2-5.4), as the contact sees it: where its
// surface is, how fast its surface moves along itself, how the body answers the contact forces
// (the equations solved with them) and the normal impulses after the update, and what the
// contact's history reports about it. The rigid wheel implements it (wheel/rigid_wheel.hpp); a
// deformable tire implements it with its own surface and its own answer.
//
// The answer to the contact forces is the system of 5.3: the body's equations of motion for the
// coming update, WheelEquation, solved together with the interface equations
// (wheel/contact_system.hpp). It is a rigid body's three equations (x, y, rotation); a body with
// more degrees of freedom at its surface needs a solve of its own there.
#include <array>
#include <string>

#include "solver/instance_name.hpp"
#include "wheel/body_surface.hpp"
#include "wheel/contact_system.hpp"

namespace wheelsoil {

class ContactBody {
 public:
  virtual ~ContactBody() = default;
  // Its degree-of-freedom block (the contact binds its velocities by this name).
  virtual std::string name() const = 0;
  virtual const InstanceName& instance() const = 0;
  virtual const BodySurface& surface() const = 0;
  // The x interval the surface can reach (the surface edges beyond it are not tested), m.
  virtual std::array<double, 2> x_extent() const = 0;
  // The speed of the surface along its tangent t (counterclockwise from the outward normal in
  // x-y, y down) relative to the body's translation, for the body's velocities `v` (its block;
  // accelerations give the acceleration), m/s: r omega for a rigid rim.
  virtual double tangential_surface_speed(const double* v) const = 0;
  // The lever arm of a tangential contact force about the axle, m (the torque column).
  virtual double tangential_lever_arm() const = 0;

  // The equations of motion for the coming update v' = v_before + kick_dt a (model.md 5.3).
  virtual WheelEquation equation(const double* v_before, double kick_dt, double friction) const = 0;
  // Takes the accelerations of the solve and the reactions of prescribed motion.
  virtual void accept_accelerations(const std::array<double, 3>& a, const std::array<double, 3>& constraint,
                                    const double* v_before, double kick_dt) = 0;
  // The translation's answer to the normal impulses after the update (model.md 5.4): the masses of
  // the vertical and the horizontal motion per unit width, and whether v_x is prescribed (the
  // body then takes no horizontal impulse; the reaction's work is booked as constraint work).
  virtual double mass() const = 0;
  virtual double horizontal_mass() const = 0;
  virtual bool x_prescribed() const = 0;
  virtual void book_constraint_work(double work) = 0;

  // What the contact's history reports of the body (model.md 12): the load the drag ratio refers
  // to, given the soil's vertical force on it and whether it is in contact (0: no load), per unit
  // width; the load the contact force ratios of contacts.csv refer to; the width; the applied
  // horizontal axle force per unit width (the drawbar pull's part); the slip.
  virtual double drag_ratio_load(double vertical_force, bool in_contact) const = 0;
  virtual double reference_load_per_width() const = 0;
  virtual double width() const = 0;
  virtual double load_x_per_width() const = 0;
  virtual double slip() const = 0;
};

}  // namespace wheelsoil
