#include "material/mohr_coulomb_return.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace wheelsoil {

namespace {

// Round-off bounds of the consistency checks. A plane value is a sum of a few products of
// stresses, so its round-off is a few 1e-16 of the stress scale; 1e-12 of the scale lies far
// above it and far below any violation that matters (the returned stress is on the surface to
// round-off either way, see map()). A determinant below 1e-12 of the product of its rows' norms
// marks a set of planes that is dependent (Tresca's three planes) or nearly so.
constexpr double kPlaneTolerance = kReturnRoundOff;
constexpr double kSingular = 1e-12;

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Inverse of the n x n matrix m (n = 1, 2, 3); false when it is singular relative to its rows.
bool invert(int n, const double m[3][3], double inv[3][3]) {
  double norm = 1.0;
  for (int i = 0; i < n; ++i) norm *= std::sqrt(m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2]);
  if (n == 1) {
    if (!(std::abs(m[0][0]) > 0.0)) return false;
    inv[0][0] = 1.0 / m[0][0];
    return true;
  }
  if (n == 2) {
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if (!(std::abs(det) > kSingular * norm)) return false;
    inv[0][0] = m[1][1] / det, inv[0][1] = -m[0][1] / det;
    inv[1][0] = -m[1][0] / det, inv[1][1] = m[0][0] / det;
    return true;
  }
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  if (!(std::abs(det) > kSingular * norm)) return false;
  inv[0][0] = c00 / det;
  inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  inv[1][0] = c01 / det;
  inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  inv[2][0] = c02 / det;
  inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return true;
}

}  // namespace

MohrCoulombReturn::MohrCoulombReturn(const MohrCoulombSurface& s, const IsotropicModuli& m)
    : moduli_(m) {
  const double half_pi = 0.5 * std::numbers::pi;
  if (!(s.cohesion >= 0.0 && std::isfinite(s.cohesion)))
    throw std::invalid_argument("cohesion must be finite and >= 0");
  if (!(s.friction_angle >= 0.0 && s.friction_angle < half_pi))
    throw std::invalid_argument("friction angle must lie in [0, 90) degrees");
  if (!(s.dilation_angle >= 0.0 && s.dilation_angle <= s.friction_angle))
    throw std::invalid_argument("dilation angle must lie in [0, friction angle]");
  if (!(s.tension_cutoff >= 0.0)) throw std::invalid_argument("tension cut-off must be >= 0");
  if (!(m.bulk > 0.0 && m.shear > 0.0)) throw std::invalid_argument("moduli must be positive");
  if (s.friction_angle == 0.0 && !(s.cohesion > 0.0))
    throw std::invalid_argument("a soil with no friction needs a positive cohesion");
  const double sf = std::sin(s.friction_angle), sp = std::sin(s.dilation_angle);
  const double k = 2.0 * s.cohesion * std::cos(s.friction_angle);
  const double apex = sf > 0.0 ? s.cohesion * std::cos(s.friction_angle) / sf
                               : std::numeric_limits<double>::infinity();
  const bool cutoff = s.tension_cutoff < apex && s.tension_cutoff < 1e299;
  apex_ = !cutoff && sf > 0.0;
  apex_stress_ = apex_ ? apex : 0.0;
  const double lambda = m.bulk - 2.0 * m.shear / 3.0;
  auto add_plane = [&](const double a[3], const double b[3], double kk) {
    Plane& p = planes_[std::size_t(plane_count_++)];
    const double trace = b[0] + b[1] + b[2];
    for (int i = 0; i < 3; ++i) p.a[i] = a[i], p.db[i] = lambda * trace + 2.0 * m.shear * b[i];
    p.k = kk;
  };
  const double a13[3] = {1 + sf, 0, -(1 - sf)}, b13[3] = {1 + sp, 0, -(1 - sp)};
  const double a23[3] = {0, 1 + sf, -(1 - sf)}, b23[3] = {0, 1 + sp, -(1 - sp)};
  const double a12[3] = {1 + sf, -(1 - sf), 0}, b12[3] = {1 + sp, -(1 - sp), 0};
  add_plane(a13, b13, k);
  add_plane(a23, b23, k);
  add_plane(a12, b12, k);
  if (cutoff) {
    for (int i = 0; i < 3; ++i) {
      double e[3] = {0, 0, 0};
      e[i] = 1.0;
      add_plane(e, e, s.tension_cutoff);
    }
  }
  add_candidates();
  if (cutoff) cutoff_ = s.tension_cutoff;
  for (int i = 0; i < plane_count_; ++i) largest_k_ = std::max(largest_k_, std::abs(planes_[std::size_t(i)].k));
}

void MohrCoulombReturn::add_candidates() {
  // Every set of one, two and three planes whose matrix A is regular, in that order.
  auto add = [&](int count, const int* planes) {
    Candidate c;
    c.count = count;
    double a[3][3] = {};
    for (int i = 0; i < count; ++i) {
      c.plane[i] = planes[i];
      for (int j = 0; j < count; ++j)
        a[i][j] = dot(planes_[std::size_t(planes[i])].a, planes_[std::size_t(planes[j])].db);
    }
    if (invert(count, a, c.inverse)) candidates_[std::size_t(candidate_count_++)] = c;
  };
  const int n = plane_count_;
  for (int i = 0; i < n; ++i) add(1, &i);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const int p[2] = {i, j};
      add(2, p);
    }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int l = j + 1; l < n; ++l) {
        const int p[3] = {i, j, l};
        add(3, p);
      }
}

double MohrCoulombReturn::plane_value(int i, const double s[3]) const {
  const Plane& p = planes_[std::size_t(i)];
  return dot(p.a, s) - p.k;
}

double MohrCoulombReturn::yield_function(const double s[3]) const {
  double f = plane_value(0, s);
  for (int i = 3; i < plane_count_; ++i) f = std::max(f, plane_value(i, s));
  return f;
}

bool MohrCoulombReturn::try_candidate(const Candidate& c, const double trial[3], double scale,
                                      double out[3], double& violation) const {
  double f[3] = {0, 0, 0}, dgamma[3] = {0, 0, 0};
  for (int i = 0; i < c.count; ++i) f[i] = plane_value(c.plane[i], trial);
  double total = 0.0;
  for (int i = 0; i < c.count; ++i) {
    for (int j = 0; j < c.count; ++j) dgamma[i] += c.inverse[i][j] * f[j];
    total += std::abs(dgamma[i]);
  }
  for (int d = 0; d < 3; ++d) out[d] = trial[d];
  for (int j = 0; j < c.count; ++j)
    for (int d = 0; d < 3; ++d) out[d] -= dgamma[j] * planes_[std::size_t(c.plane[j])].db[d];
  // Consistent: every multiplier >= 0, every plane <= 0 and the order s1 >= s2 >= s3 kept (with
  // the sorted planes, the order stands for the planes of the other sextants).
  violation = std::max({0.0, (out[1] - out[0]) / scale, (out[2] - out[1]) / scale});
  if (total > 0.0)
    for (int j = 0; j < c.count; ++j) violation = std::max(violation, -dgamma[j] / total);
  for (int i = 0; i < plane_count_; ++i)
    violation = std::max(violation, plane_value(i, out) / scale);
  return violation <= kPlaneTolerance;
}

PrincipalReturn MohrCoulombReturn::map(const double trial[3]) const {
  PrincipalReturn r;
  for (int d = 0; d < 3; ++d) r.stress[d] = trial[d], r.plastic_strain[d] = 0.0;
  double scale = std::max({std::abs(trial[0]), std::abs(trial[1]), std::abs(trial[2])});
  for (int i = 0; i < plane_count_; ++i) scale = std::max(scale, std::abs(planes_[std::size_t(i)].k));
  if (!(scale > 0.0)) return r;
  bool elastic = true;
  for (int i = 0; i < plane_count_ && elastic; ++i)
    elastic = plane_value(i, trial) <= kPlaneTolerance * scale;
  if (elastic) return r;
  // The candidates in order; the first consistent one wins. Should round-off leave none
  // consistent (not seen), the least inconsistent one is taken: the result is still a stress on
  // or next to the surface, never a loop or a NaN.
  double best_violation = std::numeric_limits<double>::infinity();
  for (int n = 0; n < candidate_count_; ++n) {
    const Candidate& c = candidates_[std::size_t(n)];
    double out[3], violation = 0.0;
    const bool consistent = try_candidate(c, trial, scale, out, violation);
    if (violation < best_violation) {
      best_violation = violation;
      for (int d = 0; d < 3; ++d) r.stress[d] = out[d];
      r.region = ReturnRegion(std::min(c.count, 3));
    }
    if (consistent) break;
  }
  if (best_violation > kPlaneTolerance && apex_) {
    // The apex of the cone: perfectly plastic, the mean stress returns to c cot(phi) and the
    // deviator vanishes (de Souza Neto et al. 2008, 8.2.2). With psi < phi the flow vectors of
    // the three planes span no volumetric direction, so no set of planes reaches it.
    for (int d = 0; d < 3; ++d) r.stress[d] = apex_stress_;
    r.region = ReturnRegion::apex;
  }
  set_plastic_strain(moduli_, trial, r);
  return r;
}

}  // namespace wheelsoil
