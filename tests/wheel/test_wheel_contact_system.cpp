// The wheel equations of model.md 5.1 and 5.3 (wheel/contact_system.hpp):
//  - Without contact the accelerations are (3.174)-(3.176): alpha = T/I, a_wy = (P_y + W)/m_w,
//    a_wx = P_x/m_w, both from the pure solver and from the coupled wheel in flight.
//  - The 3 x 3 system: for random contact configurations (mixed stick and slip, random n_i on
//    the lower half circle, masses, forces, kappa, cohesion, zeta, with and without prescribed
//    accelerations) the solution of solve_contact_system equals that of the full coupled linear
//    system, assembled here from the physical equations without any elimination:
//      unknowns   a_w (2), alpha, a_i (2) and p_i (2) of every contact node, and the constraint
//                 force (torque) of every prescribed acceleration;
//      equations  m_w a_w + sum p_i = P + W + C_xy          (wheel translation, model.md 5.1)
//                 I alpha + r sum p_i.t_i = T + C_alpha     (wheel rotation)
//                 m_i a_i - p_i = f_i                       (node i: f_i all forces but p_i)
//                 a_i.n_i - a_w.n_i = -kappa_i + g_i/dt     (normal compatibility, velocity level)
//                 a_i.t_i - a_w.t_i - r alpha = v_s,i/dt    (stick node)
//                 p_i.t_i - zeta_i mu p_i.n_i = zeta_i C_i  (slip node, Mohr-Coulomb)
//                 a_k = prescribed value                    (prescribed k; C_k = 0 otherwise)
//    The velocity-level terms are given as a gap rate g_i, a slip velocity v_s,i and a step dt,
//    and folded into F_n = f.n - m g/dt, F_t = f.t - m v_s/dt only for the 3 x 3 solver, as its
//    header says: the full system is an independent statement of the same physics.
//    Tolerance 1e-10 relative: both are direct solutions with partial pivoting of
//    well-conditioned systems (masses within a factor 100, friction <= 1), whose round-off is
//    a few 1e-16 times the condition number; 1e-10 leaves a margin of 1e4-1e5 and still detects
//    any wrong coefficient (those change the solution at order 1).
//  - The matrix of assemble_contact_system equals the vector form printed in model.md 5.3, evaluated
//    term by term (1e-12 relative: sums of a dozen O(1) terms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "test_wheel_helpers.hpp"
#include "wheel/contact_system.hpp"

namespace wheelsoil {
namespace {

// Dense Gaussian elimination with partial pivoting (row-major n x n); returns false if singular.
bool solve_dense(std::vector<double> a, std::vector<double> b, std::vector<double>& x) {
  const std::size_t n = b.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::abs(a[i * n + k]) > std::abs(a[p * n + k])) p = i;
    if (a[p * n + k] == 0.0) return false;
    if (p != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
      std::swap(b[k], b[p]);
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      const double f = a[i * n + k] / a[k * n + k];
      if (f == 0.0) continue;
      for (std::size_t j = k; j < n; ++j) a[i * n + j] -= f * a[k * n + j];
      b[i] -= f * b[k];
    }
  }
  x.assign(n, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    double s = b[i];
    for (std::size_t j = i + 1; j < n; ++j) s -= a[i * n + j] * x[j];
    x[i] = s / a[i * n + i];
  }
  return true;
}

TEST(WheelContactSystem, NoContactGivesFreeFlightAccelerations) {
  // (3.174)-(3.176) from the pure solver: no contact node, nothing but division by m_w and I.
  WheelEquation w{11.16, 1.9, 0.584, 1234.5, 101783.0 + 109.5, -321.0, 0.33, {}, {}};
  ContactSolution s;
  solve_contact_system(w, {}, s);
  EXPECT_EQ(s.ax, w.force_x / w.mass);
  EXPECT_EQ(s.ay, w.force_y / w.mass);
  EXPECT_EQ(s.alpha, w.torque / w.inertia);
  EXPECT_TRUE(s.pn.empty());
  EXPECT_EQ(s.constraint[0], 0.0);

  // The coupled wheel in flight: an axle pull upward larger than the weight, a forward push and a
  // torque; the wheel leaves the surface moving up and never touches the soil. Every step its
  // accelerations are those of (3.174)-(3.176), per unit width (model.md 1).
  Simulation sim(testing::wheel_scenario({"wheel.load=[500.0, -2000.0]", "wheel.torque=35.0",
                                                 "wheel.angle=-20.0", "wheel.inertia=1.3",
                                                 "solver.end_time=0.005"}));
  const WheelParameters& p = sim.scenario().wheels.front().wheel;
  const double b = p.width, m = p.mass / b, inertia = 1.3 / b, g = sim.scenario().soil.gravity;
  const double ax = (p.load[0] / b) / m, ay = (p.load[1] / b + m * g) / m, alpha = (p.torque / b) / inertia;
  int steps = 0;
  do {
    // Equal to within the rounding of the per-width divisions (a few ulps).
    EXPECT_DOUBLE_EQ(sim.wheel()->ax(), ax);
    EXPECT_DOUBLE_EQ(sim.wheel()->ay(), ay);
    EXPECT_DOUBLE_EQ(sim.wheel()->alpha(), alpha);
    EXPECT_EQ(sim.contact()->observables().n_contact, 0);
    sim.step();
    ++steps;
  } while (!sim.stop_reason());
  EXPECT_GT(steps, 10);
  EXPECT_LT(sim.wheel()->vy(), 0.0);  // still flying upward
  // The soil never felt the wheel: it stays at rest (geostatic state with the residual force).
  double vmax = 0.0;
  for (std::size_t n = 0; n < sim.soil().node_count(); ++n)
    vmax = std::max({vmax, std::abs(sim.soil().nodes().vx[n]), std::abs(sim.soil().nodes().vy[n])});
  EXPECT_LT(vmax, 1e-9);
}

struct Config {
  WheelEquation wheel;
  std::vector<ContactNodeEquation> nodes;
  std::vector<double> fx, fy, gap_rate, slip_velocity;  // the physical inputs of each node
  double dt;
};

Config random_config(std::mt19937& rng, int n_nodes, int prescribed_case) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto range = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  Config c;
  const double r = range(0.3, 1.0);
  const double mw = range(2.0, 30.0);
  c.wheel = WheelEquation{mw,   range(0.3, 1.0) * mw * r * r, r, range(-500.0, 500.0), range(1e3, 1e5),
                          range(-300.0, 300.0), range(0.0, 1.0), {}, {}};
  if (prescribed_case == 1) c.wheel.prescribed = {true, false, false};  // towed
  if (prescribed_case == 2) c.wheel.prescribed = {true, false, true};   // driven
  if (prescribed_case == 3) c.wheel.prescribed = {false, true, false};  // (any subset is allowed)
  for (int k = 0; k < 3; ++k)
    if (c.wheel.prescribed[std::size_t(k)]) c.wheel.prescribed_value[std::size_t(k)] = range(-200.0, 200.0);
  c.dt = range(1e-5, 1e-4);
  for (int i = 0; i < n_nodes; ++i) {
    const double theta = range(0.05, 3.09);  // lower half circle (y down): n_y > 0
    ContactNodeEquation e;
    e.mass = range(0.3, 30.0);
    e.nx = std::cos(theta), e.ny = std::sin(theta);
    const double fx = range(-3e3, 3e3), fy = range(-3e3, 3e3);
    const double g = range(-0.05, 0.05), vs = range(-5.0, 5.0);  // m/s
    e.kappa = range(0.0, 500.0);
    e.cohesion = u(rng) < 0.5 ? 0.0 : range(0.0, 500.0);
    e.state = u(rng) < 0.5 ? ContactState::stick : ContactState::slip;
    e.zeta = u(rng) < 0.5 ? 1.0 : -1.0;
    // The velocity-level form folded in as the header of contact_system.hpp states.
    e.fn = fx * e.nx + fy * e.ny - e.mass * g / c.dt;
    e.ft = fx * e.tx() + fy * e.ty() - e.mass * vs / c.dt;
    c.nodes.push_back(e);
    c.fx.push_back(fx), c.fy.push_back(fy), c.gap_rate.push_back(g), c.slip_velocity.push_back(vs);
  }
  return c;
}

// The full coupled system. Unknown order: ax, ay, alpha, then per node (aix, aiy, pix, piy), then
// the constraint of each prescribed acceleration.
struct FullSolution {
  double ax, ay, alpha;
  std::vector<double> pn, pt;
  std::array<double, 3> constraint{0.0, 0.0, 0.0};
};

FullSolution solve_full(const Config& c) {
  const WheelEquation& w = c.wheel;
  const std::size_t nn = c.nodes.size();
  std::vector<std::size_t> constrained;
  for (std::size_t k = 0; k < 3; ++k)
    if (w.prescribed[k]) constrained.push_back(k);
  const std::size_t n = 3 + 4 * nn + constrained.size();
  std::vector<double> a(n * n, 0.0), b(n, 0.0);
  auto A = [&](std::size_t row, std::size_t col) -> double& { return a[row * n + col]; };
  const std::size_t iax = 0, iay = 1, ial = 2;
  auto iaix = [](std::size_t i) { return 3 + 4 * i; };
  std::size_t row = 0;
  // Wheel translation and rotation, with the constraint unknowns.
  const std::size_t rx = row++, ry = row++, ra = row++;
  A(rx, iax) = w.mass, b[rx] = w.force_x;
  A(ry, iay) = w.mass, b[ry] = w.force_y;
  A(ra, ial) = w.inertia, b[ra] = w.torque;
  for (std::size_t i = 0; i < nn; ++i) {
    const ContactNodeEquation& e = c.nodes[i];
    const std::size_t ax_i = iaix(i), ay_i = ax_i + 1, px_i = ax_i + 2, py_i = ax_i + 3;
    A(rx, px_i) += 1.0, A(ry, py_i) += 1.0;
    A(ra, px_i) += w.radius * e.tx(), A(ra, py_i) += w.radius * e.ty();
    // Node momentum.
    std::size_t q = row++;
    A(q, ax_i) = e.mass, A(q, px_i) = -1.0, b[q] = c.fx[i];
    q = row++;
    A(q, ay_i) = e.mass, A(q, py_i) = -1.0, b[q] = c.fy[i];
    // Normal compatibility.
    q = row++;
    A(q, ax_i) = e.nx, A(q, ay_i) = e.ny, A(q, iax) = -e.nx, A(q, iay) = -e.ny;
    b[q] = -e.kappa + c.gap_rate[i] / c.dt;
    q = row++;
    if (e.state == ContactState::stick) {
      A(q, ax_i) = e.tx(), A(q, ay_i) = e.ty(), A(q, iax) = -e.tx(), A(q, iay) = -e.ty(), A(q, ial) = -w.radius;
      b[q] = c.slip_velocity[i] / c.dt;
    } else {
      A(q, px_i) = e.tx() - e.zeta * w.friction * e.nx;
      A(q, py_i) = e.ty() - e.zeta * w.friction * e.ny;
      b[q] = e.zeta * e.cohesion;
    }
  }
  for (std::size_t j = 0; j < constrained.size(); ++j) {
    const std::size_t k = constrained[j], col = 3 + 4 * nn + j;
    A(k == 0 ? rx : k == 1 ? ry : ra, col) = -1.0;  // the reaction is added to the applied force
    const std::size_t q = row++;
    A(q, k) = 1.0, b[q] = w.prescribed_value[k];
  }
  EXPECT_EQ(row, n);
  std::vector<double> x;
  EXPECT_TRUE(solve_dense(a, b, x));
  FullSolution s{x[iax], x[iay], x[ial], {}, {}, {}};
  for (std::size_t i = 0; i < nn; ++i) {
    const ContactNodeEquation& e = c.nodes[i];
    const double px = x[iaix(i) + 2], py = x[iaix(i) + 3];
    s.pn.push_back(px * e.nx + py * e.ny);
    s.pt.push_back(px * e.tx() + py * e.ty());
  }
  for (std::size_t j = 0; j < constrained.size(); ++j) s.constraint[constrained[j]] = x[3 + 4 * nn + j];
  return s;
}

TEST(WheelContactSystem, ThreeByThreeSystemEqualsFullCoupledSystem) {
  std::mt19937 rng(20240604);
  double worst_a = 0.0, worst_p = 0.0, worst_c = 0.0;
  int mixed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n_nodes = 1 + trial % 12;
    const Config c = random_config(rng, n_nodes, trial % 4);
    int n_slip = 0;
    for (const auto& e : c.nodes) n_slip += e.state == ContactState::slip;
    if (n_slip > 0 && n_slip < n_nodes) ++mixed;
    ContactSolution s;
    solve_contact_system(c.wheel, c.nodes, s);
    const FullSolution f = solve_full(c);
    // Accelerations compared as (a_x, a_y, r alpha), forces as a vector over all nodes, each
    // relative to its own norm.
    const double r = c.wheel.radius;
    const double a_norm = std::hypot(f.ax, f.ay, r * f.alpha);
    const double a_err = std::hypot(s.ax - f.ax, s.ay - f.ay, r * (s.alpha - f.alpha)) / a_norm;
    double p_norm = 0.0, p_err = 0.0;
    for (std::size_t i = 0; i < c.nodes.size(); ++i) {
      p_norm = std::max(p_norm, std::hypot(f.pn[i], f.pt[i]));
      p_err = std::max(p_err, std::hypot(s.pn[i] - f.pn[i], s.pt[i] - f.pt[i]));
    }
    p_err /= p_norm;
    double c_norm = 0.0, c_err = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      c_norm = std::max(c_norm, std::abs(f.constraint[k]) * (k == 2 ? 1.0 / r : 1.0));
      c_err = std::max(c_err, std::abs(s.constraint[k] - f.constraint[k]) * (k == 2 ? 1.0 / r : 1.0));
    }
    if (c_norm > 0.0) c_err /= c_norm;
    EXPECT_LT(a_err, 1e-10) << "trial " << trial;
    EXPECT_LT(p_err, 1e-10) << "trial " << trial;
    EXPECT_LT(c_err, 1e-10) << "trial " << trial;
    // The slip nodes of the 3 x 3 solution are at their Mohr-Coulomb force by construction.
    for (std::size_t i = 0; i < c.nodes.size(); ++i) {
      if (c.nodes[i].state == ContactState::slip) {
        EXPECT_NEAR(s.pt[i], c.nodes[i].zeta * (c.nodes[i].cohesion + c.wheel.friction * s.pn[i]),
                    1e-10 * p_norm);
      }
    }
    worst_a = std::max(worst_a, a_err), worst_p = std::max(worst_p, p_err), worst_c = std::max(worst_c, c_err);
  }
  EXPECT_GT(mixed, 200);  // most configurations mix stick and slip nodes
  std::printf("  worst relative differences: accelerations %.2e, forces %.2e, constraints %.2e (%d mixed)\n",
              worst_a, worst_p, worst_c, mixed);
}

TEST(WheelContactSystem, AssembledMatrixIsTheVectorFormOfTheSpec) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 50; ++trial) {
    const Config c = random_config(rng, 1 + trial % 9, 0);
    std::array<double, 9> A;
    std::array<double, 3> b;
    assemble_contact_system(c.wheel, c.nodes, A, b);
    const WheelEquation& w = c.wheel;
    const double r = w.radius, mu = w.friction;
    // model.md 5.3, term by term.
    double M[3][3] = {{w.mass, 0, 0}, {0, w.mass, 0}, {0, 0, w.inertia}};
    double F[3] = {w.force_x, w.force_y, w.torque};
    for (const auto& e : c.nodes) {
      const double n[2] = {e.nx, e.ny}, t[2] = {e.tx(), e.ty()};
      const double m = e.mass, z = e.zeta;
      if (e.state == ContactState::stick) {
        for (int i = 0; i < 2; ++i) {
          M[i][i] += m;
          M[i][2] += m * r * t[i];
          M[2][i] += m * r * t[i];
          F[i] += (e.fn * n[i] + e.ft * t[i]) + m * e.kappa * n[i];  // f_i in the n, t basis
        }
        M[2][2] += m * r * r;
        F[2] += r * e.ft;
      } else {
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) M[i][j] += m * (n[i] + mu * z * t[i]) * n[j];
          M[2][i] += r * mu * z * m * n[i];
          F[i] += (e.fn + m * e.kappa) * (n[i] + mu * z * t[i]) - z * e.cohesion * t[i];
        }
        F[2] += r * (mu * z * (e.fn + m * e.kappa) - z * e.cohesion);
      }
    }
    double scale_m = 0.0, scale_f = 0.0;
    for (int i = 0; i < 3; ++i) {
      scale_f = std::max(scale_f, std::abs(F[i]));
      for (int j = 0; j < 3; ++j) scale_m = std::max(scale_m, std::abs(M[i][j]));
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(b[std::size_t(i)], F[i], 1e-12 * scale_f);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(A[std::size_t(3 * i + j)], M[i][j], 1e-12 * scale_m);
    }
  }
}

}  // namespace
}  // namespace wheelsoil
