#pragma once
// The rotation of tensor- and vector-valued state over one step under updated-Lagrangian
// kinematics (model.md 2.2): the objective update of Hughes & Winget (1980),
//   A_new = Q A Q^T,  Q = (I - W dt / 2)^-1 (I + W dt / 2),
// with w = W_xy dt the rotation increment of the step (spin of the mid-step configuration). Q is
// the rotation by alpha with tan(alpha / 2) = w / 2; to first order this is the Jaumann rate
// dA = (W A - A W) dt, but Q is orthogonal, so the invariants of a rotated stress (and with them
// its distance to a yield surface) are kept exactly: a rigid rotation of a yielded state yields
// no further. For a rigid rotation by d(theta) the mid-step spin is w = 2 tan(d(theta) / 2), so
// alpha = d(theta): rigid rotations are exact.
//
// Sign: a symmetric tensor's deviatoric pair ((a_xx - a_yy)/2, a_xy) turns by -2 alpha,
//   d(a_xx) = 2 w a_xy, d(a_xy) = w (a_yy - a_xx) to first order; a vector (q_x, q_y) by -alpha,
//   d(q_x) = w q_y, d(q_y) = -w q_x.
namespace wheelsoil {

class IncrementalRotation {
 public:
  explicit IncrementalRotation(double w) {
    const double h = 0.5 * w, d = 1.0 / (1.0 + h * h);
    cos1_ = (1.0 - h * h) * d, sin1_ = w * d;  // cos alpha, sin alpha
    cos2_ = cos1_ * cos1_ - sin1_ * sin1_, sin2_ = 2.0 * sin1_ * cos1_;
  }
  void tensor(double& xx, double& yy, double& xy) const {
    const double mean = 0.5 * (xx + yy), d = 0.5 * (xx - yy);
    const double dn = d * cos2_ + xy * sin2_;
    xy = xy * cos2_ - d * sin2_;
    xx = mean + dn, yy = mean - dn;
  }
  void vector(double& x, double& y) const {
    const double xn = x * cos1_ + y * sin1_;
    y = y * cos1_ - x * sin1_;
    x = xn;
  }

 private:
  double cos1_, sin1_, cos2_, sin2_;
};

}  // namespace wheelsoil
