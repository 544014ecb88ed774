#include "handy/guidance/kinematic_guidance.h"

#include "handy/common/angles.h"

namespace handy {

KinematicGuidance::KinematicGuidance(const Vector3& E, const Matrix6& H, const DofMask& h_E,
                                     const Vector6& Kp, const Vector6& Ki)
    : E_(E), H_(H), h_E_(h_E), Kp_(Kp), Ki_(Ki) {
  P_ = H_ * TrackingTransformInverse(E_) * h_E_.asDiagonal();
}

Vector6 TrackingError(const Reference& ref, const Vector6& eta, const Vector3& E) noexcept {
  return TrackingError(ref, eta, EulerTrig(eta.tail<3>()), E);
}

Vector6 TrackingError(const Reference& ref, const Vector6& eta, const EulerTrig& c,
                      const Vector3& E) noexcept {
  return TrackingErrorOf(ref, TrackingPointPose(eta, c, E));
}

Vector6 TrackingErrorOf(const Reference& ref, const Vector6& eta_E) noexcept {
  Vector6 e = ref.eta - eta_E;
  for (int i = 3; i < 6; ++i) e(i) = Ssa(e(i));
  return e;
}

void KinematicGuidance::Evaluate(const Reference& ref, const Vector6& eta, const EulerTrig& c,
                                 const Vector6& nu, const Vector6& chi,
                                 GuidanceOutput* out) const noexcept {
  const Vector6& m = h_E_;
  out->limited = false;
  const Matrix3 R = RotationBodyToNed(c);
  const Matrix3 T2 = EulerRateMatrix(c);
  // e = eta_d - eta_E, masked (earth frame), angles wrapped.
  Vector6 e = ref.eta;
  e.head<3>() -= eta.head<3>() + R * E_;
  e.tail<3>() -= eta.tail<3>();
  for (int i = 3; i < 6; ++i) e(i) = Ssa(e(i));
  e = m.cwiseProduct(e);
  // (14b): xi = eta_d_dot + Kp e + Ki chi.
  Vector6 xi = m.cwiseProduct(ref.eta_dot + Kp_.cwiseProduct(e) + Ki_.cwiseProduct(chi));
  // A bounded translational correction c = Kp e + Ki chi: c v_max / |c| beyond v_max.
  double c_scale = 1.0;
  Vector3 c_hat = Vector3::Zero();
  if (bound_.correction_speed > 0.0) {
    const Vector3 corr = xi.head<3>() - m.head<3>().cwiseProduct(ref.eta_dot.head<3>());
    const double norm = corr.norm();
    if (norm > bound_.correction_speed) {
      c_scale = bound_.correction_speed / norm;
      c_hat = corr / norm;
      xi.head<3>() = m.head<3>().cwiseProduct(ref.eta_dot.head<3>()) + c_scale * corr;
      out->limited = true;
    }
  }
  // J⁻¹ = blockdiag(J1ᵀ, J2⁻¹), applied blockwise.
  const Matrix3 T2_inv = EulerRateMatrixInverse(c);
  Vector6 nu_tilde;
  nu_tilde.head<3>() = R.transpose() * xi.head<3>();
  nu_tilde.tail<3>() = T2_inv * xi.tail<3>();
  // Exact derivative: e_dot = eta_d_dot - J T nu (eta_E_dot), chi_dot = e.
  const Vector3 w = nu.tail<3>();
  Vector6 eta_E_dot;
  eta_E_dot.head<3>() = R * (nu.head<3>() + w.cross(E_));
  eta_E_dot.tail<3>() = T2 * w;
  const Vector6 e_dot = m.cwiseProduct(ref.eta_dot - eta_E_dot);
  Vector6 xi_dot = m.cwiseProduct(ref.eta_ddot + Kp_.cwiseProduct(e_dot) + Ki_.cwiseProduct(e));
  if (c_scale < 1.0) {  // d/dt (c v_max / |c|) = (v_max / |c|) (I - c^ c^ᵀ) c_dot
    const Vector3 corr_dot = xi_dot.head<3>() - m.head<3>().cwiseProduct(ref.eta_ddot.head<3>());
    xi_dot.head<3>() = m.head<3>().cwiseProduct(ref.eta_ddot.head<3>()) +
                       c_scale * (corr_dot - c_hat * c_hat.dot(corr_dot));
  }
  // d(J⁻¹)/dt xi + J⁻¹ xi_dot, with d(J1ᵀ)/dt = -skew(w) J1ᵀ.
  const Matrix3 T2_inv_dot = EulerRateMatrixInverseDot(c, eta_E_dot(3), eta_E_dot(4));
  Vector6 d;
  d.head<3>() = -w.cross(R.transpose() * xi.head<3>()) + R.transpose() * xi_dot.head<3>();
  d.tail<3>() = T2_inv_dot * xi.tail<3>() + T2_inv * xi_dot.tail<3>();
  out->e = e;
  out->xi = xi;
  out->nu_tilde_E = nu_tilde;
  out->nu_c = P_ * nu_tilde;  // (21) with the mask
  out->nu_c_dot = P_ * d;
  if (bound_.angle > 0.0) ApplyBound(ref, eta, c, nu, out);
}

void KinematicGuidance::ApplyBound(const Reference& ref, const Vector6& eta, const EulerTrig& c,
                                   const Vector6& nu, GuidanceOutput* out) const noexcept {
  const Matrix3 T2 = EulerRateMatrix(c);
  const Vector3 w = nu.tail<3>();
  const double g = bound_.barrier_rate, B = bound_.angle;
  for (int i = 3; i < 6; ++i) {
    if (freed_(i) == 0.0) continue;
    const int j = i - 3;
    const double q = Ssa(eta(i) - ref.eta(i));  // the compensating angle's error
    const double q_dot = T2.row(j).dot(w) - ref.eta_dot(i);
    const double rest = T2.row(j).dot(w) - T2(j, j) * w(j);  // other rates, as measured
    // -g (B + q) <= T2_jj w_j + rest - eta_d_dot_i <= g (B - q), T2_jj > 0 below 90 deg.
    const double lo = (-g * (B + q) + ref.eta_dot(i) - rest) / T2(j, j);
    const double hi = (g * (B - q) + ref.eta_dot(i) - rest) / T2(j, j);
    const double bound_dot = (-g * q_dot + ref.eta_ddot(i)) / T2(j, j);
    if (out->nu_c(i) > hi) {
      out->nu_c(i) = hi;
      out->nu_c_dot(i) = bound_dot;
      out->limited = true;
    } else if (out->nu_c(i) < lo) {
      out->nu_c(i) = lo;
      out->nu_c_dot(i) = bound_dot;
      out->limited = true;
    }
  }
}

}  // namespace handy
