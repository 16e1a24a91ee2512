#include "wheel/soil_contact_interface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace wheelsoil {

SoilContactInterface::SoilContactInterface(ContactBody& body, const ContactParameters& c,
                                           const SurfaceProfile& surface, const SurfaceProfile* undisturbed)
    : body_(body),
      law_(make_friction_law(c)),
      centripetal_(c.centripetal),
      max_iterations_(c.max_iterations),
      surface_(undisturbed ? *undisturbed : surface),
      imax_(int(surface.size()) - 1) {
  const std::size_t cap = std::size_t(imax_ + 1);
  in_contact_.assign(cap, 0);
  edge_in_contact_.assign(cap - 1, 0);
  edge_allowed_depth_.assign(cap - 1, 0.0);
  // At most every node and every edge.
  const std::size_t points = 2 * cap;
  points_.reserve(points);
  coupled_.reserve(points);
  normal_target_.reserve(points);
  normal_excess_.reserve(points);
  equations_.reserve(points);
  strength_.reserve(points);
  solution_.pn.reserve(points);
  solution_.pt.reserve(points);
  report_.reserve(points);
}

void SoilContactInterface::bind(const DofLayout& layout) {
  soil_x_ = layout.index("soil.x");
  soil_y_ = layout.index("soil.y");
  wheel_block_ = layout.index(body_.name());
}

SoilContactInterface::Velocities SoilContactInterface::velocities(const std::vector<const double*>& v) const {
  return {v[soil_x_], v[soil_y_], v[wheel_block_]};
}

SoilContactInterface::PointState SoilContactInterface::point_state(const SoilModel& soil, const ContactPoint& p,
                                                                   const double* vx, const double* vy) const {
  const NodalState& s = soil.nodes();
  const std::size_t a = p.n1, b = p.n2;
  if (!p.on_edge()) return {s.mass[a], s.fx[a], s.fy[a], vx[a], vy[a], soil.x(a), soil.y(a)};
  const double wa = 1.0 - p.xi, wb = p.xi;
  const double mass = 1.0 / (wa * wa / s.mass[a] + wb * wb / s.mass[b]);
  const double ax = wa * s.fx[a] / s.mass[a] + wb * s.fx[b] / s.mass[b];
  const double ay = wa * s.fy[a] / s.mass[a] + wb * s.fy[b] / s.mass[b];
  return {mass,
          mass * ax,
          mass * ay,
          wa * vx[a] + wb * vx[b],
          wa * vy[a] + wb * vy[b],
          wa * soil.x(a) + wb * soil.x(b),
          wa * soil.y(a) + wb * soil.y(b)};
}

void SoilContactInterface::detect_and_project(SoilModel& soil, const Velocities& v, double dt) {
  NodalState& s = soil.nodes();
  const StructuredMesh& mesh = soil.mesh();
  const BodySurface& body = body_.surface();
  const double* wv = v.wheel;
  obs_.max_projection = 0.0;
  points_.clear();
  for (int i = 0; i <= imax_; ++i) {
    const std::size_t n = mesh.node(i, 0);
    const SurfaceProximity p = body.proximity(soil.x(n), soil.y(n));
    double gap = 0.0;
    if (!in_contact_[std::size_t(i)]) {
      // Enters contact when it lies inside the body (5.2), or would at the end of the coming
      // step: then it takes part with its gap and the body meets it at its surface (no
      // penetration, so no energy is injected by the projection below).
      const double approach = (wv[0] - v.soil_x[n]) * p.nx + (wv[1] - v.soil_y[n]) * p.ny;
      if (p.distance >= 0.0 && p.distance - dt * approach >= 0.0) continue;
      in_contact_[std::size_t(i)] = 1;
      if (p.distance > 0.0) gap = p.distance;
    } else {
      obs_.max_projection = std::max(obs_.max_projection, std::abs(p.distance));
    }
    if (gap == 0.0) {
      // Onto the surface along the normal: kinematic compatibility does not drift.
      s.ux[n] += p.to_surface_x;
      s.uy[n] += p.to_surface_y;
      energies_.projection -= s.fx[n] * p.to_surface_x + s.fy[n] * p.to_surface_y;
    }
    points_.push_back({i, 0.0, gap, n, n});
  }
  const std::size_t nodes = points_.size();
  detect_edges(soil, v, dt);
  if (points_.size() > nodes)
    std::sort(points_.begin(), points_.end(),
              [](const ContactPoint& a, const ContactPoint& b) { return double(a.i) + a.xi < double(b.i) + b.xi; });
}

// An edge neither of whose nodes is in contact enters contact at its point deepest in the body
// when that point lies inside it, or would at the end of the coming step, as a node does (5.2).
// It stays in contact (its point projected onto the surface) until its normal force would be
// tensile, a node of it enters contact, or its deepest point is one of its ends. Neighbouring
// edges in contact share a node: their equations are coupled (find_couplings).
void SoilContactInterface::detect_edges(SoilModel& soil, const Velocities& v, double dt) {
  NodalState& s = soil.nodes();
  const StructuredMesh& mesh = soil.mesh();
  const BodySurface& body = body_.surface();
  const double* wv = v.wheel;
  const auto [x_from, x_to] = body_.x_extent();
  for (int i = 0; i < imax_; ++i) {
    std::uint8_t& held = edge_in_contact_[std::size_t(i)];
    if (in_contact_[std::size_t(i)] || in_contact_[std::size_t(i + 1)]) {
      held = 0;
      continue;
    }
    const std::size_t a = mesh.node(i, 0), b = mesh.node(i + 1, 0);
    if (!held && (std::max(soil.x(a), soil.x(b)) < x_from || std::min(soil.x(a), soil.x(b)) > x_to)) continue;
    const SegmentProximity sp = body.segment_proximity({soil.x(a), soil.y(a)}, {soil.x(b), soil.y(b)});
    if (!(sp.t > 0.0 && sp.t < 1.0)) {  // an end is the deepest: a node's business
      held = 0;
      continue;
    }
    const SurfaceProximity& p = sp.at;
    double& allowed = edge_allowed_depth_[std::size_t(i)];
    double gap = 0.0;
    if (!held) {
      const double vx = (1.0 - sp.t) * v.soil_x[a] + sp.t * v.soil_x[b];
      const double vy = (1.0 - sp.t) * v.soil_y[a] + sp.t * v.soil_y[b];
      const double approach = (wv[0] - vx) * p.nx + (wv[1] - vy) * p.ny;
      if (p.distance >= 0.0 && p.distance - dt * approach >= 0.0) continue;
      held = 1;
      if (p.distance > 0.0) gap = p.distance;
      // An edge that enters inside the body (a node of it has just left contact, leaving the
      // chord of model.md 5.2 inside) is held at that depth, not pushed out at once.
      allowed = p.distance < 0.0 ? -p.distance : 0.0;
    } else {
      obs_.max_projection = std::max(obs_.max_projection, std::abs(p.distance + allowed));
    }
    if (gap == 0.0) {
      // The allowed depth only shrinks, as the edge comes out. The edge moves as a whole onto
      // the surface less that depth (its nodes stay outside: the point is its deepest).
      allowed = std::min(allowed, std::max(0.0, -p.distance));
      const double mx = p.to_surface_x - allowed * p.nx, my = p.to_surface_y - allowed * p.ny;
      for (std::size_t n : {a, b}) {
        s.ux[n] += mx;
        s.uy[n] += my;
        energies_.projection -= s.fx[n] * mx + s.fy[n] * my;
      }
    }
    points_.push_back({i, sp.t, gap, a, b});
  }
}

// Contact length l_i of a node: half of each adjacent surface segment whose both ends are in
// contact. An edge point touches the body at one point of its edge: no length (its slip strength
// is friction alone, as for a node in contact alone).
double SoilContactInterface::contact_length(const SoilModel& soil, const ContactPoint& p) const {
  if (p.on_edge()) return 0.0;
  const StructuredMesh& mesh = soil.mesh();
  const int i = int(p.i);
  const std::size_t n = p.n1;
  double length = 0.0;
  for (int nb : {i - 1, i + 1}) {
    if (nb < 0 || nb > imax_ || !in_contact_[std::size_t(nb)]) continue;
    const std::size_t m2 = mesh.node(nb, 0);
    length += 0.5 * std::hypot(soil.x(m2) - soil.x(n), soil.y(m2) - soil.y(n));
  }
  return length;
}

// Two edge points of neighbouring edges share the node between them (a node in contact has no edge
// point beside it): W_kj = xi_k (1 - xi_j) / m_n.
void SoilContactInterface::find_couplings(const SoilModel& soil) {
  couplings_.clear();
  for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
    const ContactPoint &a = points_[k], &b = points_[k + 1];
    if (a.on_edge() && b.on_edge() && a.n2 == b.n1)
      couplings_.push_back({k, k + 1, a.xi * (1.0 - b.xi) / soil.nodes().mass[a.n2]});
  }
}

std::array<double, 2> SoilContactInterface::coupled_acceleration(std::size_t k) const {
  std::array<double, 2> a{0.0, 0.0};
  for (const ContactCoupling& c : couplings_) {
    if (c.k != k && c.j != k) continue;
    const std::size_t j = c.k == k ? c.j : c.k;
    const ContactNodeEquation& e = equations_[j];
    a[0] += c.w * (solution_.pn[j] * e.nx + solution_.pt[j] * e.tx());
    a[1] += c.w * (solution_.pn[j] * e.ny + solution_.pt[j] * e.ty());
  }
  return a;
}

// Interface equations of the contact nodes, all in stick to begin with (5.3).
void SoilContactInterface::build_equations(const SoilModel& soil, const Velocities& v, double dt) {
  const BodySurface& body = body_.surface();
  const double* wv = v.wheel;
  const double surface_speed = body_.tangential_surface_speed(wv);
  equations_.clear();
  strength_.clear();
  for (const ContactPoint& point : points_) {
    const PointState q = point_state(soil, point, v.soil_x, v.soil_y);
    const SurfaceProximity p = body.proximity(q.x, q.y);
    const double nx = p.nx, ny = p.ny;
    const double tx = -ny, ty = nx;
    const double m = q.mass;
    const double vix = q.vx, viy = q.vy;
    // Normal approach rate, less the gap the coming step may close (speculative contact).
    const double gap_rate = (wv[0] - vix) * nx + (wv[1] - viy) * ny - point.gap / dt;
    const double slip_velocity = wv[0] * tx + wv[1] * ty + surface_speed - (vix * tx + viy * ty);
    const double vrel_t = (vix - wv[0]) * tx + (viy - wv[1]) * ty;
    ContactNodeEquation e;
    e.mass = m;
    e.nx = nx, e.ny = ny;
    e.fn = q.fx * nx + q.fy * ny - m * gap_rate / dt;
    e.ft = q.fx * tx + q.fy * ty - m * slip_velocity / dt;
    // Centripetal term kappa_i = ((v_i - v_w).t_i)^2 / r of docs/model.md 5.3 in the velocity-level
    // form: the update v' = v + dt a and the drift x' = x + dt v' keep the node on the circle (a
    // chord of it) when the relative normal velocity after the update is -dt u_t^2 / (2 r), i.e.
    // when the acceleration carries kappa_i / 2: the other half of the curvature is already in
    // the velocity-level term, which resets the normal relative velocity every step. With the full
    // kappa_i the node would end inside the wheel by u_t^2 dt^2 / (2 r) each step and the
    // projection would push it out, feeding spurious strain energy into the soil.
    // An edge point is not a material point that follows the circle: the edge stays straight and
    // its point of contact slides along it, so the edge stays tangent to the rim with no
    // centripetal term (the rim's curvature would pull the edge into it by u_t^2 dt^2 / (2 r) per
    // step).
    e.kappa = centripetal_ && !point.on_edge() ? 0.5 * vrel_t * vrel_t / body.radius_of_curvature(q.x, q.y) : 0.0;
    const double strength = law_->strength(slip_velocity);
    strength_.push_back(strength);
    e.cohesion = strength * contact_length(soil, point);
    e.state = ContactState::stick;
    e.zeta = slip_velocity >= 0.0 ? 1.0 : -1.0;
    equations_.push_back(e);
  }
  find_couplings(soil);
}

// Separation: the interface has no tensile strength. Returns whether a point separated.
bool SoilContactInterface::separate_tensile_nodes(const SoilModel& soil) {
  std::size_t keep = 0;
  for (std::size_t k = 0; k < equations_.size(); ++k) {
    if (solution_.pn[k] < 0.0) {
      (points_[k].on_edge() ? edge_in_contact_ : in_contact_)[std::size_t(points_[k].i)] = 0;
      continue;
    }
    equations_[keep] = equations_[k];
    points_[keep] = points_[k];
    strength_[keep] = strength_[k];
    ++keep;
  }
  if (keep == equations_.size()) return false;
  equations_.resize(keep);
  points_.resize(keep);
  strength_.resize(keep);
  // A separated node takes its surface segments out of contact: the adhesion of its neighbours
  // acts on the remaining length only (l_i counts the segments that lie in contact, 5.3), or a
  // neighbour would slip above its strength.
  for (std::size_t k = 0; k < equations_.size(); ++k)
    equations_[k].cohesion = strength_[k] * contact_length(soil, points_[k]);
  find_couplings(soil);
  return true;
}

// Stick nodes above the slip limit slip; slip nodes whose slip the friction force would reverse
// stick. Returns whether a state changed.
bool SoilContactInterface::update_stick_slip_states(const SoilModel& soil, const Velocities& v, double dt) {
  const double* wv = v.wheel;
  const double mu = law_->friction_coefficient();
  const double surface_speed = body_.tangential_surface_speed(wv);
  const std::array<double, 3> a_body{solution_.ax, solution_.ay, solution_.alpha};
  const double surface_acceleration = body_.tangential_surface_speed(a_body.data());
  bool changed = false;
  for (std::size_t k = 0; k < equations_.size(); ++k) {
    ContactNodeEquation& e = equations_[k];
    const double limit = e.cohesion + mu * solution_.pn[k];
    const double pt = solution_.pt[k];
    if (e.state == ContactState::stick) {
      if (std::abs(pt) > limit * (1.0 + 1e-12)) {
        e.state = ContactState::slip;
        e.zeta = pt >= 0.0 ? 1.0 : -1.0;
        changed = true;
      }
      continue;
    }
    // Slip velocity after the update: does the friction force reverse the slip? Then stick.
    const PointState q = point_state(soil, points_[k], v.soil_x, v.soil_y);
    const double tx = e.tx(), ty = e.ty();
    const std::array<double, 2> pushed = coupled_acceleration(k);
    const double a_node_t = (q.fx * tx + q.fy * ty + pt) / e.mass + pushed[0] * tx + pushed[1] * ty;
    const double a_wheel_t = solution_.ax * tx + solution_.ay * ty + surface_acceleration;
    const double vs0 = wv[0] * tx + wv[1] * ty + surface_speed - (q.vx * tx + q.vy * ty);
    const double vs1 = vs0 + dt * (a_wheel_t - a_node_t);
    if (e.zeta * vs1 < 0.0) {
      e.state = ContactState::stick;
      changed = true;
    }
  }
  return changed;
}

void SoilContactInterface::settle_stick_slip(const SoilModel& soil, const WheelEquation& weq, const Velocities& v,
                                             double dt) {
  obs_.stick_slip_settled = false;
  int iteration = 0;
  while (iteration < max_iterations_) {
    ++iteration;
    solve_coupled_contact_system(weq, equations_, couplings_, solution_);
    if (separate_tensile_nodes(soil)) continue;
    if (!update_stick_slip_states(soil, v, dt)) {
      obs_.stick_slip_settled = true;
      break;
    }
  }
  if (equations_.empty()) solve_contact_system(weq, equations_, solution_);
  if (!obs_.stick_slip_settled && !equations_.empty()) ++unsettled_steps_;
  obs_.stick_slip_settled = obs_.stick_slip_settled || equations_.empty();
  obs_.stick_slip_iterations = iteration;
}

void SoilContactInterface::couple(SoilModel& soil, double, double kick_dt, const std::vector<const double*>& v_before) {
  const Velocities v = velocities(v_before);
  detect_and_project(soil, v, kick_dt);
  const WheelEquation weq = body_.equation(v.wheel, kick_dt, law_->friction_coefficient());
  build_equations(soil, v, kick_dt);
  settle_stick_slip(soil, weq, v, kick_dt);
  obs_.constraint = solution_.constraint;
  body_.accept_accelerations({solution_.ax, solution_.ay, solution_.alpha}, obs_.constraint, v.wheel, kick_dt);
  apply_contact_forces(soil, v, kick_dt);
  update_contact_range();
  measure_edge_penetration(soil);
  const SurfacePoint lowest = body_.surface().lowest_point();
  obs_.sinkage = lowest.y - surface_.y_at(lowest.x);
}

// Forces on the soil nodes, interface dissipation, drag and the contact report; an edge point's
// force is split (1 - xi, xi) between its nodes.
void SoilContactInterface::apply_contact_forces(SoilModel& soil, const Velocities& v, double dt) {
  NodalState& s = soil.nodes();
  const double* wv = v.wheel;
  // The body's velocities after the update, from the accelerations of the solve (accepted above).
  const std::array<double, 3> wv1{wv[0] + dt * solution_.ax, wv[1] + dt * solution_.ay, wv[2] + dt * solution_.alpha};
  const double wvx1 = wv1[0], wvy1 = wv1[1];
  const double speed0 = body_.tangential_surface_speed(wv), speed1 = body_.tangential_surface_speed(wv1.data());
  const double lever = body_.tangential_lever_arm();
  obs_.drag = obs_.thrust = obs_.rolling_resistance = obs_.vertical_force = obs_.hourglass_vertical_force = 0.0;
  obs_.torque = 0.0;
  obs_.n_contact = int(equations_.size());
  obs_.n_stick = obs_.n_slip = 0;
  report_.clear();
  normal_target_.clear();
  mark_coupled_nodes(soil);
  for (std::size_t k = 0; k < equations_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const ContactPoint& point = points_[k];
    const PointState q = point_state(soil, point, v.soil_x, v.soil_y);
    const double tx = e.tx(), ty = e.ty();
    const double pn = solution_.pn[k], pt = solution_.pt[k];
    const double px = pn * e.nx + pt * tx, py = pn * e.ny + pt * ty;
    // Relative velocity of the point w.r.t. the wheel surface point, before and after the update.
    const std::array<double, 2> pushed = coupled_acceleration(k);
    const double vix1 = q.vx + dt * ((q.fx + px) / e.mass + pushed[0]);
    const double viy1 = q.vy + dt * ((q.fy + py) / e.mass + pushed[1]);
    const double rel0x = q.vx - (wv[0] + speed0 * tx), rel0y = q.vy - (wv[1] + speed0 * ty);
    const double rel1x = vix1 - (wvx1 + speed1 * tx), rel1y = viy1 - (wvy1 + speed1 * ty);
    const double midx = 0.5 * (rel0x + rel1x), midy = 0.5 * (rel0y + rel1y);
    normal_target_.push_back(rel1x * e.nx + rel1y * e.ny);
    energies_.friction -= pt * (midx * tx + midy * ty) * dt;
    energies_.impact -= pn * (midx * e.nx + midy * e.ny) * dt;
    obs_.drag += px;
    obs_.vertical_force += py;
    if (point.on_edge())
      obs_.hourglass_vertical_force -=
          (1.0 - point.xi) * soil.hourglass_force_y(point.n1) + point.xi * soil.hourglass_force_y(point.n2);
    else
      obs_.hourglass_vertical_force -= soil.hourglass_force_y(point.n1);
    obs_.torque -= lever * pt;  // the wheel takes -pt along t at the rim (its surface speed r omega t)
    if (px > 0.0) obs_.rolling_resistance += px;
    else obs_.thrust -= px;
    if (e.state == ContactState::stick) ++obs_.n_stick;
    else ++obs_.n_slip;
    const double angle = std::atan2(e.ny, e.nx) * 180.0 / M_PI;
    report_.push_back({int(point.i), point.xi, q.x, q.y, angle, pn, pt, e.state});
  }
  for (std::size_t k = 0; k < equations_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const ContactPoint& point = points_[k];
    const double px = solution_.pn[k] * e.nx + solution_.pt[k] * e.tx();
    const double py = solution_.pn[k] * e.ny + solution_.pt[k] * e.ty();
    if (!point.on_edge()) {
      s.fx[point.n1] += px;
      s.fy[point.n1] += py;
      continue;
    }
    s.fx[point.n1] += (1.0 - point.xi) * px, s.fy[point.n1] += (1.0 - point.xi) * py;
    s.fx[point.n2] += point.xi * px, s.fy[point.n2] += point.xi * py;
  }
}

// The marks count the contacts that couple a node (one, unless two bodies hold it): a contact
// takes its own marks back and adds its new ones, so it leaves the other contacts' alone.
void SoilContactInterface::mark_coupled_nodes(SoilModel& soil) {
  std::vector<std::uint8_t>& marks = soil.coupled_nodes();
  for (std::size_t n : coupled_) --marks[n];
  coupled_.clear();
  for (const ContactPoint& p : points_) {
    coupled_.push_back(p.n1);
    if (p.n2 != p.n1) coupled_.push_back(p.n2);
  }
  std::sort(coupled_.begin(), coupled_.end());
  coupled_.erase(std::unique(coupled_.begin(), coupled_.end()), coupled_.end());
  for (std::size_t n : coupled_)
    if (++marks[n] > 1) ++shared_nodes_;
}

void SoilContactInterface::measure_edge_penetration(const SoilModel& soil) {
  // Every surface edge; an edge between two contact nodes is a chord of the rim, inside it by
  // l^2 / (8 R) (R its radius of curvature) by construction, which is not counted.
  const StructuredMesh& mesh = soil.mesh();
  const BodySurface& body = body_.surface();
  obs_.edge_penetration = 0.0;
  const auto [x_from, x_to] = body_.x_extent();
  for (int i = 0; i < imax_; ++i) {
    const std::size_t n1 = mesh.node(i, 0), n2 = mesh.node(i + 1, 0);
    const SurfacePoint a{soil.x(n1), soil.y(n1)}, b{soil.x(n2), soil.y(n2)};
    if (std::max(a.x, b.x) < x_from || std::min(a.x, b.x) > x_to) continue;  // not under the rim
    double depth = body.segment_depth(a, b);
    if (depth == 0.0) continue;
    if (in_contact_[std::size_t(i)] && in_contact_[std::size_t(i + 1)]) {
      const double l2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
      depth -= l2 / (8.0 * body.radius_of_curvature(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)));
    }
    obs_.edge_penetration = std::max(obs_.edge_penetration, depth);
  }
}

void SoilContactInterface::update_contact_range() {
  if (report_.empty()) {
    obs_.first_node = obs_.last_node = -1;
    obs_.first_angle = obs_.last_angle = std::numeric_limits<double>::quiet_NaN();
  } else {
    obs_.first_node = report_.front().i, obs_.first_angle = report_.front().angle_deg;
    obs_.last_node = report_.back().i, obs_.last_angle = report_.back().angle_deg;
  }
}

void SoilContactInterface::after_velocity_update(SoilModel& soil, const std::vector<double*>& v) {
  // The hour-glass correction has just changed the velocities of the contact nodes, so their
  // normal velocity no longer matches the wheel's and the drift would carry them off the circle
  // (the projection would then feed spurious strain energy into the soil). Normal impulses J_i
  // between each contact node and the wheel restore the normal relative velocity u_i =
  // (v_i - v_w).n_i that the contact forces had set, u*_i (the chord of the circle, the gap of a
  // speculative contact); they pass through the wheel centre (no torque) and conserve momentum:
  //   u_i + J_i / m_i + sum_j J_j (n_j . n_i) / m_w = u*_i,
  // solved with the Woodbury identity: J_i = -m_i w_i + m_i n_i . S^{-1} b, w_i = u_i - u*_i,
  //   S = m_w I + sum m_i n_i n_i^T,  b = sum m_i w_i n_i.
  // An edge point's impulse is split (1 - xi, xi) between its nodes and changes the point's
  // velocity by J / m_eff (its e.mass); no two points share a node (detect_edges). The kinetic
  // energy lost is summed node by node as the impulses are applied.
  if (points_.empty()) return;
  const NodalState& s = soil.nodes();
  double* vx = v[soil_x_];
  double* vy = v[soil_y_];
  double* wv = v[wheel_block_];
  const double mass = body_.mass(), mass_x = body_.horizontal_mass();
  double s11 = mass_x, s12 = 0.0, s22 = mass, b1 = 0.0, b2 = 0.0;
  normal_excess_.clear();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const ContactPoint& p = points_[k];
    const double px = p.on_edge() ? (1.0 - p.xi) * vx[p.n1] + p.xi * vx[p.n2] : vx[p.n1];
    const double py = p.on_edge() ? (1.0 - p.xi) * vy[p.n1] + p.xi * vy[p.n2] : vy[p.n1];
    const double u = (px - wv[0]) * e.nx + (py - wv[1]) * e.ny - normal_target_[k];
    normal_excess_.push_back(u);
    s11 += e.mass * e.nx * e.nx, s12 += e.mass * e.nx * e.ny, s22 += e.mass * e.ny * e.ny;
    b1 += e.mass * u * e.nx, b2 += e.mass * u * e.ny;
  }
  const double ke_wheel_before = 0.5 * (mass_x * wv[0] * wv[0] + mass * wv[1] * wv[1]);
  // Towed and driven motion prescribe v_x: along x the wheel then behaves as infinitely heavy
  // (the towing reaction takes the x-part of the impulses), so S^{-1} loses its x row and column
  // and v_x is left alone; otherwise the impulses would slow a towed wheel down. The reaction's
  // work J_x v_x is external work.
  const bool x_prescribed = body_.x_prescribed();
  const double det = s11 * s22 - s12 * s12;
  const double q1 = x_prescribed ? 0.0 : (s22 * b1 - s12 * b2) / det;  // S^{-1} b
  const double q2 = x_prescribed ? b2 / s22 : (s11 * b2 - s12 * b1) / det;
  if (couplings_.empty()) {
    for (std::size_t k = 0; k < points_.size(); ++k) {  // the excess becomes the impulse J_k
      const ContactNodeEquation& e = equations_[k];
      normal_excess_[k] = -e.mass * normal_excess_[k] + e.mass * (e.nx * q1 + e.ny * q2);
    }
  } else {
    coupled_normal_impulses(x_prescribed);
  }
  double jx = 0.0, jy = 0.0, ke_lost = 0.0;
  const auto push = [&](std::size_t n, double share_x, double share_y) {
    const double m = s.mass[n];
    const double vx0 = vx[n], vy0 = vy[n];
    vx[n] += share_x / m;
    vy[n] += share_y / m;
    ke_lost += 0.5 * m * ((vx0 * vx0 + vy0 * vy0) - (vx[n] * vx[n] + vy[n] * vy[n]));
  };
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const ContactNodeEquation& e = equations_[k];
    const ContactPoint& p = points_[k];
    const double ix = normal_excess_[k] * e.nx, iy = normal_excess_[k] * e.ny;
    if (p.on_edge()) {
      push(p.n1, (1.0 - p.xi) * ix, (1.0 - p.xi) * iy);
      push(p.n2, p.xi * ix, p.xi * iy);
    } else {
      push(p.n1, ix, iy);
    }
    jx += ix, jy += iy;
  }
  const double reaction_work = x_prescribed ? jx * wv[0] : 0.0;
  if (!x_prescribed) wv[0] -= jx / mass_x;
  wv[1] -= jy / mass;
  ke_lost += ke_wheel_before - 0.5 * (mass_x * wv[0] * wv[0] + mass * wv[1] * wv[1]);
  energies_.impact += ke_lost + reaction_work;
  body_.book_constraint_work(reaction_work);
}

// Points that share a node (find_couplings): the impulses solve, for every point k,
//   sum_j (W_kj n_k . n_j + n_kx n_jx / m_x + n_ky n_jy / m_w) J_j = -(u_k - u*_k)
// (no m_x term when v_x is prescribed), W_kk = 1 / m_k: a dense system; normal_excess_ holds
// u - u* on entry and J on return.
void SoilContactInterface::coupled_normal_impulses(bool x_prescribed) {
  const std::size_t n = points_.size();
  const double inverse_x = x_prescribed ? 0.0 : 1.0 / body_.horizontal_mass(), inverse_y = 1.0 / body_.mass();
  const auto size = Eigen::Index(n);
  Eigen::MatrixXd K(size, size);
  Eigen::VectorXd rhs(size);
  for (std::size_t k = 0; k < n; ++k) {
    const ContactNodeEquation& a = equations_[k];
    rhs(Eigen::Index(k)) = -normal_excess_[k];
    for (std::size_t j = 0; j < n; ++j) {
      const ContactNodeEquation& c = equations_[j];
      K(Eigen::Index(k), Eigen::Index(j)) = a.nx * c.nx * inverse_x + a.ny * c.ny * inverse_y + (k == j ? 1.0 / a.mass : 0.0);
    }
  }
  for (const ContactCoupling& c : couplings_) {
    const ContactNodeEquation &a = equations_[c.k], &b = equations_[c.j];
    const double w = c.w * (a.nx * b.nx + a.ny * b.ny);
    K(Eigen::Index(c.k), Eigen::Index(c.j)) += w;
    K(Eigen::Index(c.j), Eigen::Index(c.k)) += w;
  }
  const Eigen::VectorXd impulses = K.partialPivLu().solve(rhs);
  for (std::size_t k = 0; k < n; ++k) normal_excess_[k] = impulses(Eigen::Index(k));
}

void SoilContactInterface::add_history(HistorySection section, HistoryRecord& r) const {
  if (section == HistorySection::losses) {
    r.add("energy_friction", energies_.friction, ColumnRole::dissipated);
    r.add("energy_impact", energies_.impact, ColumnRole::dissipated);
    return;
  }
  if (section != HistorySection::state) return;
  // drag / P_y; in gear mode drag / the soil's vertical force on the wheel, empty in flight.
  const double load = body_.drag_ratio_load(obs_.vertical_force, obs_.n_contact > 0);
  r.add("drag", obs_.drag);
  r.add("drag_total", obs_.drag * body_.width());
  r.add("drag_ratio", load != 0.0 ? obs_.drag / load : HistoryRecord::nan);
  r.add("vertical_force", obs_.vertical_force);
  // The share of the wheel's load that the hour-glass forces of the contact nodes carry (a wheel
  // riding on hour-glass springs, model.md 2.7.2); empty out of contact.
  r.add("hourglass_load_share",
        obs_.n_contact > 0 && obs_.vertical_force != 0.0 ? obs_.hourglass_vertical_force / obs_.vertical_force
                                                          : HistoryRecord::nan);
  r.add("sinkage", obs_.sinkage);
  r.add("sinkage_ratio", obs_.sinkage / body_.surface().characteristic_size());
  r.add("edge_penetration", obs_.edge_penetration);
  r.add("thrust", obs_.thrust);
  r.add("rolling_resistance", obs_.rolling_resistance);
  r.add("torque", obs_.torque);
  r.add("torque_total", obs_.torque * body_.width());
  // DBP = -P_x (docs/model.md 5.1): the applied axle force plus, in towed or driven motion, the
  // reaction that keeps v_x prescribed.
  r.add("drawbar_pull", -(body_.load_x_per_width() + obs_.constraint[0]));
  r.add("slip", body_.slip());
  r.add_integer("contact_first", obs_.first_node);
  r.add_integer("contact_last", obs_.last_node);
  r.add("angle_first", obs_.first_angle);
  r.add("angle_last", obs_.last_angle);
  r.add_integer("n_contact", obs_.n_contact);
  r.add_integer("n_stick", obs_.n_stick);
  r.add_integer("n_slip", obs_.n_slip);
}

// The observables are recomputed by the next couple(), and so are the marks of the coupled nodes
// (not kept: a restart starts with none, in the soil and here, and they are read only after the
// next couple() has made them); the contact report is kept field by field
// (its struct has padding, whose bytes must not reach the checkpoint): a restart that ends at
// once still writes the end-of-run contacts.
void SoilContactInterface::shift_window() {
  auto shift = [](auto& v) {
    if (v.empty()) return;
    std::copy(v.begin() + 1, v.end(), v.begin());
    v.back() = 0;
  };
  shift(in_contact_), shift(edge_in_contact_), shift(edge_allowed_depth_);
  // The soil's marks moved with its nodes (surface nodes: n = i); the one of node 0 left.
  coupled_.erase(std::remove(coupled_.begin(), coupled_.end(), std::size_t(0)), coupled_.end());
  for (std::size_t& n : coupled_) --n;
  for (ContactNodeReport& c : report_) --c.i;
  for (ContactPoint& p : points_) --p.i, --p.n1, --p.n2;
}

void SoilContactInterface::visit(Archive& a) {
  std::size_t size = report_.size();
  a.value("contact.report_size", size);
  if (a.loading()) report_.resize(size);
  for (ContactNodeReport& c : report_) {
    a.value("contact.report.i", c.i);
    for (double* x : {&c.edge, &c.x, &c.y, &c.angle_deg, &c.normal_force, &c.tangential_force}) a.value("contact.report.value", *x);
    a.value("contact.report.state", c.state);
  }
  a.array("contact.in_contact", in_contact_);
  a.array("contact.edge_in_contact", edge_in_contact_);
  a.array("contact.edge_allowed_depth", edge_allowed_depth_);
  a.array("contact.points", points_, true);
  a.array("contact.equations", equations_, true);
  a.array("contact.couplings", couplings_, true);
  a.array("contact.normal_target", normal_target_, true);
  a.value("contact.energies", energies_);
  a.value("contact.unsettled", unsettled_steps_);
  a.value("contact.shared_nodes", shared_nodes_);
}

}  // namespace wheelsoil
