#include "wheel/wheel_soil_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wheelsoil {

WheelSoilContact::WheelSoilContact(const WheelParameters& w, const ContactParameters& c, const SoilModel& soil)
    : motion_(w.motion),
      contact_(c),
      radius_(w.radius),
      width_(w.width),
      mass_(w.mass / w.width),
      inertia_(w.moment_of_inertia() / w.width),
      load_{w.load[0] / w.width, w.load[1] / w.width},
      torque_(w.torque / w.width),
      weight_(w.mass / w.width * soil.settings().gravity),
      imax_(soil.mesh().imax) {
  const StructuredMesh& mesh = soil.mesh();
  for (int i = 0; i <= imax_; ++i) {
    surface_x0_.push_back(mesh.x[mesh.node(i, 0)]);
    surface_y0_.push_back(mesh.y[mesh.node(i, 0)]);
  }
  double xt = 0.0;
  if (w.touchdown_x) {
    xt = *w.touchdown_x;
    if (xt < surface_x0_.front() || xt > surface_x0_.back())
      throw std::invalid_argument("the touch-down point x = " + std::to_string(xt) + " m lies outside the soil surface");
  } else {
    const int node = w.touchdown_node.value_or(0);
    if (node < 0 || node > imax_)
      throw std::invalid_argument("touchdown_node " + std::to_string(node) + " is not a surface node (0.." +
                                  std::to_string(imax_) + ")");
    xt = surface_x0_[std::size_t(node)];
  }
  // Lowest point of the wheel on the surface at the touch-down point (y down: centre above it).
  d_ = {xt, surface_y0(xt) - radius_, 0.0};
  for (int i = 0; i <= imax_; ++i) {
    const double dist = std::hypot(surface_x0_[std::size_t(i)] - d_[0], surface_y0_[std::size_t(i)] - d_[1]);
    if (dist < radius_ * (1.0 - 1e-9))
      throw std::invalid_argument("the wheel would start inside the soil: surface node " + std::to_string(i) +
                                  " lies " + std::to_string(radius_ - dist) +
                                  " m inside it (uneven surface? choose another touch-down point)");
  }
  const double angle = w.angle_deg * M_PI / 180.0;
  v_ = {w.speed * std::cos(angle), w.speed * std::sin(angle), w.omega};
  if (motion_ == WheelMotion::driven) {
    // slip s = (r omega - v_x) / (r omega)  =>  r omega = v_x / (1 - s)
    target_omega_ = v_[0] / (radius_ * (1.0 - w.slip));
    v_[2] = target_omega_;
  }
  in_contact_.assign(std::size_t(imax_ + 1), 0);
  newly_in_contact_.assign(std::size_t(imax_ + 1), 0);
  const std::size_t cap = std::size_t(imax_ + 1);
  contact_list_.reserve(cap);
  gap_.reserve(cap);
  normal_target_.reserve(cap);
  equations_.reserve(cap);
  strength_.reserve(cap);
  previous_state_.reserve(cap);
  solution_.pn.reserve(cap);
  solution_.pt.reserve(cap);
  report_.reserve(cap);
  // Flight before any contact: (3.174)-(3.176).
  a_ = {load_[0] / mass_, (load_[1] + weight_) / mass_, torque_ / inertia_};
}

std::vector<DofBlock> WheelSoilContact::dof_blocks() { return {{d_.data(), v_.data(), a_.data(), 3}}; }

double WheelSoilContact::surface_y0(double x) const {
  if (x <= surface_x0_.front()) return surface_y0_.front();
  if (x >= surface_x0_.back()) return surface_y0_.back();
  const auto it = std::upper_bound(surface_x0_.begin(), surface_x0_.end(), x);
  const std::size_t k = std::size_t(it - surface_x0_.begin());
  const double s = (x - surface_x0_[k - 1]) / (surface_x0_[k] - surface_x0_[k - 1]);
  return surface_y0_[k - 1] + s * (surface_y0_[k] - surface_y0_[k - 1]);
}

void WheelSoilContact::detect_and_project(SoilModel& soil, const std::vector<const double*>& v_before,
                                          double dt) {
  NodalState& s = soil.nodes();
  const StructuredMesh& mesh = soil.mesh();
  const double* svx = v_before[0];
  const double* svy = v_before[1];
  const double* wv = v_before[2];
  obs_.max_projection = 0.0;
  contact_list_.clear();
  gap_.clear();
  for (int i = 0; i <= imax_; ++i) {
    const std::size_t n = mesh.node(i, 0);
    const double dx = soil.x(n) - d_[0], dy = soil.y(n) - d_[1];
    const double dist = std::hypot(dx, dy);
    double gap = 0.0;
    if (!in_contact_[std::size_t(i)]) {
      // Enters contact when it lies inside the wheel (5.2), or would at the end of the coming
      // step: then it takes part with its gap and the wheel meets it at the circle (no
      // penetration, so no energy is injected by the projection below).
      const double approach = ((wv[0] - svx[n]) * dx + (wv[1] - svy[n]) * dy) / std::max(dist, 1e-300);
      if (dist >= radius_ && dist - radius_ - dt * approach >= 0.0) continue;
      in_contact_[std::size_t(i)] = 1;
      if (dist > radius_) gap = dist - radius_;
    } else {
      obs_.max_projection = std::max(obs_.max_projection, std::abs(dist - radius_));
    }
    if (gap == 0.0 && dist > 0.0) {
      // Onto the circle along n_i: kinematic compatibility does not drift.
      const double scale = radius_ / dist - 1.0;
      s.ux[n] += scale * dx;
      s.uy[n] += scale * dy;
      energies_.projection -= s.fx[n] * scale * dx + s.fy[n] * scale * dy;
    }
    contact_list_.push_back(i);
    gap_.push_back(gap);
  }
}

void WheelSoilContact::couple(SoilModel& soil, double, double kick_dt, const std::vector<const double*>& v_before) {
  detect_and_project(soil, v_before, kick_dt);
  NodalState& s = soil.nodes();
  const StructuredMesh& mesh = soil.mesh();
  const double* svx = v_before[0];
  const double* svy = v_before[1];
  const double* wv = v_before[2];
  const double r = radius_, dt = kick_dt;

  WheelEquation weq{mass_, inertia_, r, load_[0], load_[1] + weight_, torque_, contact_.friction, {}, {}};
  if (motion_ == WheelMotion::towed || motion_ == WheelMotion::driven) weq.prescribed[0] = true;  // a_wx = 0
  if (motion_ == WheelMotion::driven) {
    weq.prescribed[2] = true;
    weq.prescribed_value[2] = (target_omega_ - wv[2]) / dt;
  }

  // Contact length: half of each adjacent surface segment whose both ends are in contact.
  auto contact_length = [&](int i) {
    const std::size_t n = mesh.node(i, 0);
    double length = 0.0;
    for (int nb : {i - 1, i + 1}) {
      if (nb < 0 || nb > imax_ || !in_contact_[std::size_t(nb)]) continue;
      const std::size_t m2 = mesh.node(nb, 0);
      length += 0.5 * std::hypot(soil.x(m2) - soil.x(n), soil.y(m2) - soil.y(n));
    }
    return length;
  };

  // Interface equations of the contact nodes, all in stick to begin with (5.3).
  equations_.clear();
  strength_.clear();
  for (std::size_t k = 0; k < contact_list_.size(); ++k) {
    const int i = contact_list_[k];
    const std::size_t n = mesh.node(i, 0);
    const double dist = std::hypot(soil.x(n) - d_[0], soil.y(n) - d_[1]);
    const double nx = (soil.x(n) - d_[0]) / dist, ny = (soil.y(n) - d_[1]) / dist;
    const double tx = -ny, ty = nx;
    const double m = s.mass[n];
    const double vix = svx[n], viy = svy[n];
    // Normal approach rate, less the gap the coming step may close (speculative contact).
    const double gap_rate = (wv[0] - vix) * nx + (wv[1] - viy) * ny - gap_[k] / dt;
    const double slip_velocity = wv[0] * tx + wv[1] * ty + r * wv[2] - (vix * tx + viy * ty);
    const double vrel_t = (vix - wv[0]) * tx + (viy - wv[1]) * ty;
    ContactNodeEquation e;
    e.mass = m;
    e.nx = nx, e.ny = ny;
    e.fn = s.fx[n] * nx + s.fy[n] * ny - m * gap_rate / dt;
    e.ft = s.fx[n] * tx + s.fy[n] * ty - m * slip_velocity / dt;
    // Centripetal term kappa_i = ((v_i - v_w).t_i)^2 / r of SPEC 5.3 in the velocity-level form:
    // the update v' = v + dt a and the drift x' = x + dt v' keep the node on the circle (a chord of
    // it) when the relative normal velocity after the update is -dt u_t^2 / (2 r), i.e. when the
    // acceleration carries kappa_i / 2: the other half of the curvature is already in the
    // velocity-level term, which resets the normal relative velocity every step. With the full
    // kappa_i the node would end inside the wheel by u_t^2 dt^2 / (2 r) each step and the
    // projection would push it out, feeding spurious strain energy into the soil.
    e.kappa = contact_.centripetal ? 0.5 * vrel_t * vrel_t / r : 0.0;
    double strength = contact_.adhesion;
    if (contact_.law == FrictionLawKind::rate_dependent)
      strength += contact_.rate_a * std::log(1.0 + std::abs(slip_velocity) / contact_.rate_v0);
    strength_.push_back(strength);
    e.cohesion = strength * contact_length(i);
    e.state = ContactState::stick;
    e.zeta = slip_velocity >= 0.0 ? 1.0 : -1.0;
    equations_.push_back(e);
  }

  // Stick-slip iteration.
  obs_.stick_slip_settled = false;
  int iteration = 0;
  while (iteration < contact_.max_iterations) {
    ++iteration;
    solve_contact_system(weq, equations_, solution_);
    bool changed = false;
    // Separation: the interface has no tensile strength.
    std::size_t keep = 0;
    for (std::size_t k = 0; k < equations_.size(); ++k) {
      if (solution_.pn[k] < 0.0) {
        in_contact_[std::size_t(contact_list_[k])] = 0;
        changed = true;
        continue;
      }
      equations_[keep] = equations_[k];
      contact_list_[keep] = contact_list_[k];
      gap_[keep] = gap_[k];
      strength_[keep] = strength_[k];
      ++keep;
    }
    if (changed) {
      equations_.resize(keep);
      contact_list_.resize(keep);
      gap_.resize(keep);
      strength_.resize(keep);
      // A separated node takes its surface segments out of contact: the adhesion of its
      // neighbours acts on the remaining length only (SPEC 5.3: l_i counts the segments that lie
      // in contact). Before this, a node next to one that separated in this iteration kept the
      // adhesion of the lost segment, and slipped above its Mohr-Coulomb strength
      // (test_wheel_stick_slip.cpp).
      for (std::size_t k = 0; k < equations_.size(); ++k)
        equations_[k].cohesion = strength_[k] * contact_length(contact_list_[k]);
      continue;
    }
    for (std::size_t k = 0; k < equations_.size(); ++k) {
      ContactNodeEquation& e = equations_[k];
      const double limit = e.cohesion + contact_.friction * solution_.pn[k];
      const double pt = solution_.pt[k];
      if (e.state == ContactState::stick) {
        if (std::abs(pt) > limit * (1.0 + 1e-12)) {
          e.state = ContactState::slip;
          e.zeta = pt >= 0.0 ? 1.0 : -1.0;
          changed = true;
        }
      } else {
        // Slip velocity after the update: does the friction force reverse the slip? Then stick.
        const std::size_t n = mesh.node(contact_list_[k], 0);
        const double tx = e.tx(), ty = e.ty();
        const double a_node_t = (s.fx[n] * tx + s.fy[n] * ty + pt) / e.mass;
        const double a_wheel_t = solution_.ax * tx + solution_.ay * ty + r * solution_.alpha;
        const double vs0 = wv[0] * tx + wv[1] * ty + r * wv[2] - (svx[n] * tx + svy[n] * ty);
        const double vs1 = vs0 + dt * (a_wheel_t - a_node_t);
        if (e.zeta * vs1 < 0.0) {
          e.state = ContactState::stick;
          changed = true;
        }
      }
    }
    if (!changed) {
      obs_.stick_slip_settled = true;
      break;
    }
  }
  if (equations_.empty()) solve_contact_system(weq, equations_, solution_);
  if (!obs_.stick_slip_settled && !equations_.empty()) ++unsettled_steps_;
  obs_.stick_slip_settled = obs_.stick_slip_settled || equations_.empty();
  obs_.stick_slip_iterations = iteration;
  a_ = {solution_.ax, solution_.ay, solution_.alpha};
  obs_.constraint = solution_.constraint;

  // Forces on the soil nodes, interface dissipation, derived quantities.
  const double wvx1 = wv[0] + dt * a_[0], wvy1 = wv[1] + dt * a_[1], om1 = wv[2] + dt * a_[2];
  obs_.drag = obs_.thrust = obs_.rolling_resistance = 0.0;
  obs_.n_contact = int(equations_.size());
  obs_.n_stick = obs_.n_slip = 0;
  report_.clear();
  normal_target_.clear();
  std::vector<std::uint8_t>& coupled = soil.coupled_nodes();
  for (int i = 0; i <= imax_; ++i) coupled[mesh.node(i, 0)] = 0;
  for (int i : contact_list_) coupled[mesh.node(i, 0)] = 1;
  for (std::size_t k = 0; k < equations_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const int i = contact_list_[k];
    const std::size_t n = mesh.node(i, 0);
    const double tx = e.tx(), ty = e.ty();
    const double pn = solution_.pn[k], pt = solution_.pt[k];
    const double px = pn * e.nx + pt * tx, py = pn * e.ny + pt * ty;
    // Relative velocity of the node w.r.t. the wheel surface point, before and after the update.
    const double vix1 = svx[n] + dt * (s.fx[n] + px) / e.mass, viy1 = svy[n] + dt * (s.fy[n] + py) / e.mass;
    const double rel0x = svx[n] - (wv[0] + r * wv[2] * tx), rel0y = svy[n] - (wv[1] + r * wv[2] * ty);
    const double rel1x = vix1 - (wvx1 + r * om1 * tx), rel1y = viy1 - (wvy1 + r * om1 * ty);
    const double midx = 0.5 * (rel0x + rel1x), midy = 0.5 * (rel0y + rel1y);
    normal_target_.push_back(rel1x * e.nx + rel1y * e.ny);
    energies_.friction -= pt * (midx * tx + midy * ty) * dt;
    energies_.impact -= pn * (midx * e.nx + midy * e.ny) * dt;
    s.fx[n] += px;
    s.fy[n] += py;
    obs_.drag += px;
    if (px > 0.0) obs_.rolling_resistance += px; else obs_.thrust -= px;
    if (e.state == ContactState::stick) ++obs_.n_stick; else ++obs_.n_slip;
    const double angle = std::atan2(e.ny, e.nx) * 180.0 / M_PI;
    report_.push_back({i, soil.x(n), soil.y(n), angle, pn, pt, e.state});
  }
  // Work of the axle load, weight and torque over the update (the same discrete form as the soil's
  // forces, SoilModel::accelerations_from_forces), and the kinetic energy after it.
  energies_.external_work += dt * (load_[0] * 0.5 * (wv[0] + wvx1) + (load_[1] + weight_) * 0.5 * (wv[1] + wvy1) +
                                   torque_ * 0.5 * (wv[2] + om1));
  kinetic_after_update_ = 0.5 * mass_ * (wvx1 * wvx1 + wvy1 * wvy1) + 0.5 * inertia_ * om1 * om1;
  energies_.constraint_work += dt * (obs_.constraint[0] * 0.5 * (wv[0] + wvx1) +
                                     obs_.constraint[1] * 0.5 * (wv[1] + wvy1) +
                                     obs_.constraint[2] * 0.5 * (wv[2] + om1));
  if (report_.empty()) {
    obs_.first_node = obs_.last_node = -1;
    obs_.first_angle = obs_.last_angle = std::numeric_limits<double>::quiet_NaN();
  } else {
    obs_.first_node = report_.front().i, obs_.first_angle = report_.front().angle_deg;
    obs_.last_node = report_.back().i, obs_.last_angle = report_.back().angle_deg;
  }
  obs_.sinkage = d_[1] + r - surface_y0(d_[0]);
}

void WheelSoilContact::after_velocity_update(SoilModel& soil, const std::vector<double*>& v) {
  // The hour-glass correction has just changed the velocities of the contact nodes, so their
  // normal velocity no longer matches the wheel's and the drift would carry them off the circle
  // (the projection would then feed spurious strain energy into the soil). Normal impulses J_i
  // between each contact node and the wheel restore the normal relative velocity u_i =
  // (v_i - v_w).n_i that the contact forces had set, u*_i (the chord of the circle, the gap of a
  // speculative contact); they pass through the wheel centre (no torque) and conserve momentum:
  //   u_i + J_i / m_i + sum_j J_j (n_j . n_i) / m_w = u*_i,
  // solved with the Woodbury identity: J_i = -m_i w_i + m_i n_i . S^{-1} b, w_i = u_i - u*_i,
  //   S = m_w I + sum m_i n_i n_i^T,  b = sum m_i w_i n_i.
  if (contact_list_.empty()) return;
  const StructuredMesh& mesh = soil.mesh();
  const NodalState& s = soil.nodes();
  double* vx = v[0];
  double* vy = v[1];
  double* wv = v[2];
  double s11 = mass_, s12 = 0.0, s22 = mass_, b1 = 0.0, b2 = 0.0, ke_before = 0.0;
  for (std::size_t k = 0; k < contact_list_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const std::size_t n = mesh.node(contact_list_[k], 0);
    const double u = (vx[n] - wv[0]) * e.nx + (vy[n] - wv[1]) * e.ny - normal_target_[k];
    s11 += e.mass * e.nx * e.nx, s12 += e.mass * e.nx * e.ny, s22 += e.mass * e.ny * e.ny;
    b1 += e.mass * u * e.nx, b2 += e.mass * u * e.ny;
    ke_before += 0.5 * s.mass[n] * (vx[n] * vx[n] + vy[n] * vy[n]);
  }
  ke_before += 0.5 * mass_ * (wv[0] * wv[0] + wv[1] * wv[1]);
  // Towed and driven motion prescribe v_x: along x the wheel then behaves as infinitely heavy
  // (the towing reaction takes the x-part of the impulses), so S^{-1} loses its x row and column
  // and v_x is left alone. (Without this the impulses slowed a towed wheel down by 20 % over
  // 0.06 s of the reference landing; test_wheel_friction.cpp.) The reaction's work J_x v_x is
  // external work.
  const bool x_prescribed = motion_ == WheelMotion::towed || motion_ == WheelMotion::driven;
  const double det = s11 * s22 - s12 * s12;
  const double q1 = x_prescribed ? 0.0 : (s22 * b1 - s12 * b2) / det;  // S^{-1} b
  const double q2 = x_prescribed ? b2 / s22 : (s11 * b2 - s12 * b1) / det;
  double jx = 0.0, jy = 0.0, ke_after = 0.0;
  for (std::size_t k = 0; k < contact_list_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const std::size_t n = mesh.node(contact_list_[k], 0);
    const double u = (vx[n] - wv[0]) * e.nx + (vy[n] - wv[1]) * e.ny - normal_target_[k];
    const double impulse = -e.mass * u + e.mass * (e.nx * q1 + e.ny * q2);
    vx[n] += impulse * e.nx / s.mass[n];
    vy[n] += impulse * e.ny / s.mass[n];
    jx += impulse * e.nx, jy += impulse * e.ny;
    ke_after += 0.5 * s.mass[n] * (vx[n] * vx[n] + vy[n] * vy[n]);
  }
  const double reaction_work = x_prescribed ? jx * wv[0] : 0.0;
  if (!x_prescribed) wv[0] -= jx / mass_;
  wv[1] -= jy / mass_;
  ke_after += 0.5 * mass_ * (wv[0] * wv[0] + wv[1] * wv[1]);
  energies_.impact += ke_before - ke_after + reaction_work;
  energies_.constraint_work += reaction_work;
}

// The observables are recomputed by the next couple(); the contact report is saved field by
// field (its struct has padding, whose bytes must not reach the checkpoint): a restart that ends
// at once still writes the end-of-run contacts.
void WheelSoilContact::save(ArchiveWriter& a) const {
  a.value("wheel.report_size", report_.size());
  for (const ContactNodeReport& c : report_) {
    a.value("wheel.report.i", c.i);
    for (double v : {c.x, c.y, c.angle_deg, c.normal_force, c.tangential_force}) a.value("wheel.report.value", v);
    a.value("wheel.report.state", c.state);
  }
  a.value("wheel.d", d_);
  a.value("wheel.v", v_);
  a.value("wheel.a", a_);
  a.array("wheel.in_contact", in_contact_);
  a.array("wheel.contact_list", contact_list_);
  a.array("wheel.equations", equations_);
  a.array("wheel.normal_target", normal_target_);
  a.value("wheel.energies", energies_);
  a.value("wheel.unsettled", unsettled_steps_);
  a.value("wheel.kinetic_after_update", kinetic_after_update_);
}

void WheelSoilContact::load(ArchiveReader& a) {
  std::size_t size = 0;
  a.value("wheel.report_size", size);
  report_.resize(size);
  for (ContactNodeReport& c : report_) {
    a.value("wheel.report.i", c.i);
    for (double* v : {&c.x, &c.y, &c.angle_deg, &c.normal_force, &c.tangential_force}) a.value("wheel.report.value", *v);
    a.value("wheel.report.state", c.state);
  }
  a.value("wheel.d", d_);
  a.value("wheel.v", v_);
  a.value("wheel.a", a_);
  a.array("wheel.in_contact", in_contact_);
  a.array("wheel.contact_list", contact_list_, true);
  a.array("wheel.equations", equations_, true);
  a.array("wheel.normal_target", normal_target_, true);
  a.value("wheel.energies", energies_);
  a.value("wheel.unsettled", unsettled_steps_);
  a.value("wheel.kinetic_after_update", kinetic_after_update_);
}

double WheelSoilContact::kinetic_energy() const {
  return 0.5 * mass_ * (v_[0] * v_[0] + v_[1] * v_[1]) + 0.5 * inertia_ * v_[2] * v_[2];
}

double WheelSoilContact::external_work() const { return energies_.external_work; }

double WheelSoilContact::slip() const {
  const double ro = radius_ * v_[2];
  return ro == 0.0 ? std::numeric_limits<double>::quiet_NaN() : (ro - v_[0]) / ro;
}

}  // namespace wheelsoil
