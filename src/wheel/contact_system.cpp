#include "wheel/contact_system.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelsoil {

void assemble_contact_system(const WheelEquation& w, const std::vector<ContactNodeEquation>& nodes,
                             std::array<double, 9>& A, std::array<double, 3>& b) {
  const double r = w.radius, mu = w.friction;
  A = {w.horizontal_mass(), 0.0, 0.0, 0.0, w.mass, 0.0, 0.0, 0.0, w.inertia};
  b = {w.force_x, w.force_y, w.torque};
  for (const ContactNodeEquation& c : nodes) {
    const double m = c.mass, nx = c.nx, ny = c.ny, tx = c.tx(), ty = c.ty();
    if (c.state == ContactState::stick) {
      // p_i = m a_w + m r alpha t - m kappa n - (F_n n + F_t t)
      A[0] += m, A[4] += m;
      A[2] += m * r * tx, A[5] += m * r * ty;
      A[6] += m * r * tx, A[7] += m * r * ty, A[8] += m * r * r;
      b[0] += c.fn * nx + c.ft * tx + m * c.kappa * nx;
      b[1] += c.fn * ny + c.ft * ty + m * c.kappa * ny;
      b[2] += r * c.ft;
    } else {
      // p_i = N (n + mu zeta t) + zeta C_i t,  N = m (a_w.n - kappa) - F_n
      const double sx = nx + mu * c.zeta * tx, sy = ny + mu * c.zeta * ty;
      A[0] += m * sx * nx, A[1] += m * sx * ny;
      A[3] += m * sy * nx, A[4] += m * sy * ny;
      A[6] += r * mu * c.zeta * m * nx, A[7] += r * mu * c.zeta * m * ny;
      const double q = c.fn + m * c.kappa;
      const double adhesion = c.zeta * c.cohesion;
      b[0] += q * sx - adhesion * tx;
      b[1] += q * sy - adhesion * ty;
      b[2] += r * (mu * c.zeta * q - adhesion);
    }
  }
}

namespace {

// Gaussian elimination with partial pivoting of a 3 x 3 system.
std::array<double, 3> solve3(std::array<double, 9> A, std::array<double, 3> b) {
  for (int k = 0; k < 3; ++k) {
    int p = k;
    for (int i = k + 1; i < 3; ++i)
      if (std::abs(A[std::size_t(3 * i + k)]) > std::abs(A[std::size_t(3 * p + k)])) p = i;
    if (A[std::size_t(3 * p + k)] == 0.0) throw std::runtime_error("singular wheel contact system");
    if (p != k) {
      for (int j = 0; j < 3; ++j) std::swap(A[std::size_t(3 * k + j)], A[std::size_t(3 * p + j)]);
      std::swap(b[std::size_t(k)], b[std::size_t(p)]);
    }
    for (int i = k + 1; i < 3; ++i) {
      const double f = A[std::size_t(3 * i + k)] / A[std::size_t(3 * k + k)];
      for (int j = k; j < 3; ++j) A[std::size_t(3 * i + j)] -= f * A[std::size_t(3 * k + j)];
      b[std::size_t(i)] -= f * b[std::size_t(k)];
    }
  }
  std::array<double, 3> x{};
  for (int i = 2; i >= 0; --i) {
    double s = b[std::size_t(i)];
    for (int j = i + 1; j < 3; ++j) s -= A[std::size_t(3 * i + j)] * x[std::size_t(j)];
    x[std::size_t(i)] = s / A[std::size_t(3 * i + i)];
  }
  return x;
}

}  // namespace

void solve_contact_system(const WheelEquation& w, const std::vector<ContactNodeEquation>& nodes,
                          ContactSolution& s) {
  std::array<double, 9> A;
  std::array<double, 3> b;
  assemble_contact_system(w, nodes, A, b);
  // Prescribed accelerations: the row of a prescribed unknown becomes "x_k = value"; its column
  // moves to the right-hand side. The constraint reaction is the residual of the original row.
  const std::array<double, 9> A0 = A;
  const std::array<double, 3> b0 = b;
  for (int k = 0; k < 3; ++k) {
    if (!w.prescribed[std::size_t(k)]) continue;
    const double v = w.prescribed_value[std::size_t(k)];
    for (int i = 0; i < 3; ++i) {
      b[std::size_t(i)] -= A[std::size_t(3 * i + k)] * v;
      A[std::size_t(3 * i + k)] = 0.0;
    }
    for (int j = 0; j < 3; ++j) A[std::size_t(3 * k + j)] = 0.0;
    A[std::size_t(4 * k)] = 1.0;
    b[std::size_t(k)] = v;
  }
  const std::array<double, 3> x = solve3(A, b);
  s.constraint = {0.0, 0.0, 0.0};
  s.ax = x[0], s.ay = x[1], s.alpha = x[2];
  for (int k = 0; k < 3; ++k) {
    if (!w.prescribed[std::size_t(k)]) continue;
    double row = -b0[std::size_t(k)];
    for (int j = 0; j < 3; ++j) row += A0[std::size_t(3 * k + j)] * x[std::size_t(j)];
    s.constraint[std::size_t(k)] = row;  // the external force (torque) that had to be added
  }
  s.pn.resize(nodes.size());
  s.pt.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ContactNodeEquation& c = nodes[i];
    const double an = s.ax * c.nx + s.ay * c.ny, at = s.ax * c.tx() + s.ay * c.ty();
    s.pn[i] = c.mass * (an - c.kappa) - c.fn;
    s.pt[i] = c.state == ContactState::stick ? c.mass * (at + w.radius * s.alpha) - c.ft
                                             : c.zeta * (c.cohesion + w.friction * s.pn[i]);
  }
}

}  // namespace wheelsoil
