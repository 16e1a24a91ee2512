#include "wheel/rigid_wheel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wheelsoil {

namespace {

// x of the first contact: touchdown_x, or the initial x of surface node touchdown_node.
double touchdown_x(const WheelParameters& w, const SurfaceProfile& surface) {
  if (w.touchdown_x) {
    const double xt = *w.touchdown_x;
    if (xt < surface.rear() || xt > surface.front())
      throw std::invalid_argument(
          "the touch-down point wheel.touchdown_x = " + std::to_string(xt) +
          " m (default 3 ft) lies outside the soil surface, x = " + std::to_string(surface.rear()) +
          " .. " + std::to_string(surface.front()) + " m");
    return xt;
  }
  const int node = w.touchdown_node.value_or(0);
  const int imax = int(surface.size()) - 1;
  if (node < 0 || node > imax)
    throw std::invalid_argument("touchdown_node " + std::to_string(node) + " is not a surface node (0.." +
                                std::to_string(imax) + ")");
  return surface.x(std::size_t(node));
}

}  // namespace

RigidWheel::RigidWheel(const WheelParameters& w, double gravity, const SurfaceProfile& surface,
                       const InstanceName& instance)
    : instance_(instance),
      motion_(w.motion),
      width_(w.width),
      mass_(w.mass / w.width),
      inertia_(w.moment_of_inertia() / w.width),
      load_{w.load[0] / w.width, w.load[1] / w.width},
      torque_(w.torque / w.width),
      weight_(w.mass / w.width * gravity),
      mass_x_(w.mass / w.width),
      reference_load_(w.load[1] / w.width),
      surface_(d_.data(), w.radius) {
  const double r = w.radius;
  const double xt = touchdown_x(w, surface);
  // Lowest point of the wheel on the surface at the touch-down point (y down: centre above it).
  d_ = {xt, surface.y_at(xt) - r, 0.0};
  for (std::size_t i = 0; i < surface.size(); ++i) {
    const double dist = std::hypot(surface.x(i) - d_[0], surface.y(i) - d_[1]);
    if (dist < r * (1.0 - 1e-9))
      throw std::invalid_argument("the wheel would start inside the soil: surface node " + std::to_string(i) +
                                  " lies " + std::to_string(r - dist) +
                                  " m inside it (uneven surface? choose another touch-down point)");
  }
  const double angle = w.angle_deg * M_PI / 180.0;
  v_ = {w.speed * std::cos(angle), w.speed * std::sin(angle), w.omega};
  if (motion_ == WheelMotion::driven) {
    // slip s = (r omega - v_x) / (r omega)  =>  r omega = v_x / (1 - s)
    target_omega_ = v_[0] / (r * (1.0 - w.slip));
    v_[2] = target_omega_;
  }
  // Flight before any contact: (3.174)-(3.176).
  a_ = {load_[0] / mass_, (load_[1] + weight_) / mass_, torque_ / inertia_};
}

void RigidWheel::attach_gear(double sprung_mass, double horizontal_force, double reference_load) {
  mass_x_ = mass_ + sprung_mass;
  load_[0] = horizontal_force;
  reference_load_ = reference_load;
  a_[0] = load_[0] / mass_x_;
}

std::vector<DofBlock> RigidWheel::dof_blocks() { return {{name(), d_.data(), v_.data(), a_.data(), 3}}; }

WheelEquation RigidWheel::equation(const double* v_before, double kick_dt, double friction) const {
  WheelEquation e{mass_, inertia_, radius(), load_[0], load_[1] + weight_ + axle_force_, torque_, friction, {}, {},
                  mass_x_};
  if (x_prescribed()) e.prescribed[0] = true;  // a_wx = 0
  if (motion_ == WheelMotion::driven) {
    e.prescribed[2] = true;
    e.prescribed_value[2] = (target_omega_ - v_before[2]) / kick_dt;
  }
  return e;
}

void RigidWheel::accept_accelerations(const std::array<double, 3>& a, const std::array<double, 3>& constraint,
                                      const double* wv, double dt) {
  a_ = a;
  // Work of the axle load, weight and torque over the update (the same discrete form as the soil's
  // forces, SoilModel::accelerations_from_forces), and the kinetic energy after it.
  const double wvx1 = wv[0] + dt * a_[0], wvy1 = wv[1] + dt * a_[1], om1 = wv[2] + dt * a_[2];
  external_work_ += dt * (load_[0] * 0.5 * (wv[0] + wvx1) + (load_[1] + weight_) * 0.5 * (wv[1] + wvy1) +
                          torque_ * 0.5 * (wv[2] + om1));
  kinetic_after_update_ = 0.5 * (mass_x_ * wvx1 * wvx1 + mass_ * wvy1 * wvy1) + 0.5 * inertia_ * om1 * om1;
  centred_vy_ = 0.5 * (wv[1] + wvy1);
  constraint_work_ += dt * (constraint[0] * 0.5 * (wv[0] + wvx1) + constraint[1] * 0.5 * (wv[1] + wvy1) +
                            constraint[2] * 0.5 * (wv[2] + om1));
}

double RigidWheel::kinetic_energy() const {
  return 0.5 * (mass_x_ * v_[0] * v_[0] + mass_ * v_[1] * v_[1]) + 0.5 * inertia_ * v_[2] * v_[2];
}

double RigidWheel::slip() const {
  const double ro = radius() * v_[2], scale = std::max(std::abs(v_[0]), std::abs(ro));
  return scale == 0.0 ? 0.0 : (ro - v_[0]) / scale;
}

void RigidWheel::add_history(HistorySection section, HistoryRecord& r) const {
  if (section == HistorySection::state) {
    r.add("x_w", d_[0]);
    r.add("y_w", d_[1]);
    r.add("vx_w", v_[0]);
    r.add("vy_w", v_[1]);
    r.add("omega", v_[2]);
    r.add("alpha", a_[2]);
  } else if (section == HistorySection::kinetic) {
    r.add("ke_wheel", kinetic_after_update_, ColumnRole::kinetic);
  }
}

void RigidWheel::visit(Archive& a) {
  a.value("wheel.d", d_);
  a.value("wheel.v", v_);
  a.value("wheel.a", a_);
  a.value("wheel.external_work", external_work_);
  a.value("wheel.constraint_work", constraint_work_);
  a.value("wheel.kinetic_after_update", kinetic_after_update_);
  a.value("wheel.axle_force", axle_force_);
  a.value("wheel.centred_vy", centred_vy_);
}

}  // namespace wheelsoil
