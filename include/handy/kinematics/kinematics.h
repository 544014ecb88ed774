// Kinematics of paper section 2.2: J(eta) of eq. (1)-(2), its inverse and time derivatives,
// the tracking-point transform T of eq. (4)-(6) and the pose and velocity of the tracking point E.
//
// Conventions (docs/conventions.md section 1): NED earth frame, body x forward / y starboard /
// z down, ZYX Euler angles. J1 = Rz(psi) Ry(theta) Rx(phi) maps body to NED (Fossen 2021,
// eq. 2.18); eq. (2b) prints the product in the opposite order, which does not match (2c).
// skew(a) b = a x b. The paper's S(lambda) of eq. (5) is -skew(lambda), so S(E) nu2 = nu2 x E.
#pragma once

#include <algorithm>
#include <cmath>

#include "handy/common/types.h"

namespace handy {

/// A 3x3 matrix from its nine entries, row by row. Entry by entry rather than Eigen's comma
/// initializer (`m << ...`), whose out-of-line operator, with its running row and column
/// checks (Eigen's assertions on, as CI builds) costs about 20 instructions a matrix; the
/// entries are the same expressions, so the same numbers.
HANDY_STEP_INLINE Matrix3 Matrix3FromRows(double a00, double a01, double a02, double a10,
                                          double a11, double a12, double a20, double a21,
                                          double a22) noexcept {
  Matrix3 m;
  m(0, 0) = a00;
  m(0, 1) = a01;
  m(0, 2) = a02;
  m(1, 0) = a10;
  m(1, 1) = a11;
  m(1, 2) = a12;
  m(2, 0) = a20;
  m(2, 1) = a21;
  m(2, 2) = a22;
  return m;
}

/// Cross-product matrix, Skew(a) * b = a x b.
inline Matrix3 Skew(const Vector3& a) noexcept {
  return Matrix3FromRows(0.0, -a.z(), a.y(),  //
                         a.z(), 0.0, -a.x(),  //
                         -a.y(), a.x(), 0.0);
}

/// The paper's S(lambda) of eq. (5): S(lambda) = -Skew(lambda).
inline Matrix3 PaperS(const Vector3& lambda) noexcept { return -Skew(lambda); }

/// Sines and cosines of the Euler angles, computed once and shared by J1, J2, J2⁻¹ and g(eta).
struct EulerTrig {
  double cphi, sphi, cth, sth, cpsi, spsi;
  explicit EulerTrig(const Vector3& eta2) noexcept
      : cphi(std::cos(eta2.x())),
        sphi(std::sin(eta2.x())),
        cth(std::cos(eta2.y())),
        sth(std::sin(eta2.y())),
        cpsi(std::cos(eta2.z())),
        spsi(std::sin(eta2.z())) {}
  constexpr EulerTrig(double cphi_, double sphi_, double cth_, double sth_, double cpsi_,
                      double spsi_) noexcept
      : cphi(cphi_), sphi(sphi_), cth(cth_), sth(sth_), cpsi(cpsi_), spsi(spsi_) {}
};

/// The trig of eta2 + d from the trig c of eta2, by the angle-addition formulas with sin d and
/// cos d from their Taylor series: an RK4 stage moves the angles by d = h k (a few mrad), so
/// this replaces three sincos calls per stage. Beyond |d| = 0.05 rad it computes directly.
/// Truncation error below 6e-18 (the first omitted terms, d^9/9! and d^10/10!, at d = 0.05).
inline EulerTrig ShiftedEulerTrig(const EulerTrig& c, const Vector3& eta2,
                                  const Vector3& d) noexcept {
  if (!(std::abs(d.x()) <= 0.05 && std::abs(d.y()) <= 0.05 && std::abs(d.z()) <= 0.05)) {
    return EulerTrig(Vector3(eta2 + d));  // large steps, and NaN
  }
  // Coefficients 1/n! with their signs, Horner form in x^2 (multiplying: a division by a
  // constant is not turned into a product without fast-math).
  constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0;
  constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0;
  const auto sin_cos = [&](double x, double* sx, double* cx) {
    const double x2 = x * x;
    *sx = x + x * x2 * (s3 + x2 * (s5 + x2 * s7));
    *cx = 1.0 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * c8)));
  };
  double sa, ca, sb, cb, sc, cc;
  sin_cos(d.x(), &sa, &ca);
  sin_cos(d.y(), &sb, &cb);
  sin_cos(d.z(), &sc, &cc);
  return EulerTrig(c.cphi * ca - c.sphi * sa, c.sphi * ca + c.cphi * sa,  //
                   c.cth * cb - c.sth * sb, c.sth * cb + c.cth * sb,      //
                   c.cpsi * cc - c.spsi * sc, c.spsi * cc + c.cpsi * sc);
}

/// J1 = Rz(psi) Ry(theta) Rx(phi), body to NED (paper eq. 2b in Fossen's ZYX form).
HANDY_STEP_INLINE Matrix3 RotationBodyToNed(const EulerTrig& c) noexcept {
  return Matrix3FromRows(c.cpsi * c.cth, -c.spsi * c.cphi + c.cpsi * c.sth * c.sphi,
                         c.spsi * c.sphi + c.cpsi * c.cphi * c.sth,  //
                         c.spsi * c.cth, c.cpsi * c.cphi + c.sphi * c.sth * c.spsi,
                         -c.cpsi * c.sphi + c.sth * c.spsi * c.cphi,  //
                         -c.sth, c.cth * c.sphi, c.cth * c.cphi);
}

// Unit quaternions q = [eta, eps1, eps2, eps3] (scalar first, Fossen 2021 section 2.2.2): the
// attitude without the Euler angles' singularity, for the quaternion plant (sim/plant.h).

/// R(q) = I3 + 2 eta S(eps) + 2 S(eps)^2, body to NED (Fossen 2021 section 2.2.2), for a unit q.
inline Matrix3 RotationFromQuaternion(const Vector4& q) noexcept {
  const Matrix3 S = Skew(q.tail<3>());
  return Matrix3::Identity() + 2.0 * q(0) * S + 2.0 * S * S;
}

/// q_dot = T_q(q) omega, T_q = 1/2 [-eps^T; eta I3 + S(eps)] (Fossen 2021 section 2.2.2), omega
/// the body angular velocity [p, q, r].
inline Vector4 QuaternionRate(const Vector4& q, const Vector3& w) noexcept {
  const Vector3 eps = q.tail<3>();
  Vector4 d;
  d(0) = -0.5 * eps.dot(w);
  d.tail<3>() = 0.5 * (q(0) * w + eps.cross(w));
  return d;
}

/// The unit quaternion of the ZYX Euler angles [phi, theta, psi]: q = q_z(psi) q_y(theta)
/// q_x(phi), the rotation of J1 (paper eq. 2b), with eta >= 0.
inline Vector4 QuaternionFromEuler(const Vector3& eta2) noexcept {
  const double cr = std::cos(0.5 * eta2.x()), sr = std::sin(0.5 * eta2.x());
  const double cp = std::cos(0.5 * eta2.y()), sp = std::sin(0.5 * eta2.y());
  const double cy = std::cos(0.5 * eta2.z()), sy = std::sin(0.5 * eta2.z());
  Vector4 q(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy);
  return q(0) < 0.0 ? Vector4(-q) : q;
}

/// The ZYX Euler angles of a rotation matrix (Fossen 2021 section 2.2.1): phi = atan2(R32, R33),
/// theta = -asin(R31), psi = atan2(R21, R11); phi and psi in (-pi, pi], theta in [-pi/2, pi/2].
inline Vector3 EulerFromRotation(const Matrix3& R) noexcept {
  const double r31 = std::clamp(R(2, 0), -1.0, 1.0);  // rounding may leave |R31| at 1 + 1e-16
  return Vector3(std::atan2(R(2, 1), R(2, 2)), -std::asin(r31), std::atan2(R(1, 0), R(0, 0)));
}

/// J2, Euler-angle rates from body rates, eta2_dot = J2 nu2 (paper eq. 2c). Singular at
/// theta = ±pi/2; callers check cos(theta) (the simulator stops there with a message).
HANDY_STEP_INLINE Matrix3 EulerRateMatrix(const EulerTrig& c) noexcept {
  const double sec = 1.0 / c.cth;  // one division, not three (the plant calls this 4 x a step)
  const double tth = c.sth * sec;
  return Matrix3FromRows(1.0, c.sphi * tth, c.cphi * tth,  //
                         0.0, c.cphi, -c.sphi,             //
                         0.0, c.sphi * sec, c.cphi * sec);
}

/// J2⁻¹, body rates from Euler-angle rates (Fossen 2021, eq. 2.41).
inline Matrix3 EulerRateMatrixInverse(const EulerTrig& c) noexcept {
  return Matrix3FromRows(1.0, 0.0, -c.sth,             //
                         0.0, c.cphi, c.cth * c.sphi,  //
                         0.0, -c.sphi, c.cth * c.cphi);
}

/// d(J2⁻¹)/dt for Euler-angle rates phi_dot, theta_dot.
inline Matrix3 EulerRateMatrixInverseDot(const EulerTrig& c, double phi_dot,
                                         double theta_dot) noexcept {
  return Matrix3FromRows(
      0.0, 0.0, -c.cth * theta_dot,                                                    //
      0.0, -c.sphi * phi_dot, -c.sth * theta_dot * c.sphi + c.cth * c.cphi * phi_dot,  //
      0.0, -c.cphi * phi_dot, -c.sth * theta_dot * c.cphi - c.cth * c.sphi * phi_dot);
}

/// dJ2/dt for Euler-angle rates phi_dot, theta_dot (derivative of eq. 2c).
inline Matrix3 EulerRateMatrixDot(const EulerTrig& c, double phi_dot, double theta_dot) noexcept {
  const double ct2 = c.cth * c.cth;
  const double tth = c.sth / c.cth;
  return Matrix3FromRows(0.0, c.cphi * tth * phi_dot + c.sphi / ct2 * theta_dot,
                         -c.sphi * tth * phi_dot + c.cphi / ct2 * theta_dot,  //
                         0.0, -c.sphi * phi_dot, -c.cphi * phi_dot,           //
                         0.0, (c.cphi * phi_dot + c.sphi * tth * theta_dot) / c.cth,
                         (-c.sphi * phi_dot + c.cphi * tth * theta_dot) / c.cth);
}

/// J(eta) = blockdiag(J1, J2) (paper eq. 2a).
inline Matrix6 KinematicMatrix(const EulerTrig& c) noexcept {
  Matrix6 J = Matrix6::Zero();
  J.topLeftCorner<3, 3>() = RotationBodyToNed(c);
  J.bottomRightCorner<3, 3>() = EulerRateMatrix(c);
  return J;
}
inline Matrix6 KinematicMatrix(const Vector6& eta) noexcept {
  return KinematicMatrix(EulerTrig(eta.tail<3>()));
}

/// J(eta)⁻¹ = blockdiag(J1ᵀ, J2⁻¹).
inline Matrix6 KinematicMatrixInverse(const EulerTrig& c) noexcept {
  Matrix6 Ji = Matrix6::Zero();
  Ji.topLeftCorner<3, 3>() = RotationBodyToNed(c).transpose();
  Ji.bottomRightCorner<3, 3>() = EulerRateMatrixInverse(c);
  return Ji;
}

/// dJ/dt along the motion nu: J1_dot = J1 skew(nu2), J2_dot from phi_dot and theta_dot.
inline Matrix6 KinematicMatrixDot(const EulerTrig& c, const Vector6& nu) noexcept {
  const Vector3 w = nu.tail<3>();
  const Vector3 eta2_dot = EulerRateMatrix(c) * w;
  Matrix6 Jd = Matrix6::Zero();
  Jd.topLeftCorner<3, 3>() = RotationBodyToNed(c) * Skew(w);
  Jd.bottomRightCorner<3, 3>() = EulerRateMatrixDot(c, eta2_dot.x(), eta2_dot.y());
  return Jd;
}

/// d(J⁻¹)/dt along the motion nu; equals -J⁻¹ J_dot J⁻¹ (docs/conventions.md section 2).
inline Matrix6 KinematicMatrixInverseDot(const EulerTrig& c, const Vector6& nu) noexcept {
  const Vector3 w = nu.tail<3>();
  const Vector3 eta2_dot = EulerRateMatrix(c) * w;
  Matrix6 D = Matrix6::Zero();
  // d(J1ᵀ)/dt = (J1 skew(w))ᵀ = -skew(w) J1ᵀ.
  D.topLeftCorner<3, 3>() = -Skew(w) * RotationBodyToNed(c).transpose();
  D.bottomRightCorner<3, 3>() = EulerRateMatrixInverseDot(c, eta2_dot.x(), eta2_dot.y());
  return D;
}

/// eta_dot = J(eta) nu (paper eq. 1), without forming J.
HANDY_STEP_INLINE Vector6 EtaDot(const EulerTrig& c, const Vector6& nu) noexcept {
  Vector6 d;
  d.head<3>() = RotationBodyToNed(c) * nu.head<3>();
  d.tail<3>() = EulerRateMatrix(c) * nu.tail<3>();
  return d;
}

/// T of paper eq. (4): nu_E = T nu, with S(E) = -skew(E) (eq. 6), so v_E = v + omega x E.
inline Matrix6 TrackingTransform(const Vector3& E) noexcept {
  Matrix6 T = Matrix6::Identity();
  T.topRightCorner<3, 3>() = PaperS(E);
  return T;
}

/// T⁻¹ = [[I, -S(E)], [0, I]].
inline Matrix6 TrackingTransformInverse(const Vector3& E) noexcept {
  Matrix6 Ti = Matrix6::Identity();
  Ti.topRightCorner<3, 3>() = -PaperS(E);
  return Ti;
}

/// Pose of the tracking point E in NED: eta_E = [p + J1 E; eta2] (E shares the body attitude).
inline Vector6 TrackingPointPose(const Vector6& eta, const EulerTrig& c,
                                 const Vector3& E) noexcept {
  Vector6 eta_E = eta;
  eta_E.head<3>() += RotationBodyToNed(c) * E;
  return eta_E;
}

/// Velocity of E in NED: eta_E_dot = J(eta) T nu (paper eqs. 1 and 3).
inline Vector6 TrackingPointVelocity(const EulerTrig& c, const Vector3& E,
                                     const Vector6& nu) noexcept {
  Vector6 nu_E = nu;
  nu_E.head<3>() += nu.tail<3>().cross(E);  // S(E) nu2 = nu2 x E
  return EtaDot(c, nu_E);
}

/// Body-origin pose that puts E at position p_E with attitude eta2.
inline Vector6 BodyPoseFromTrackingPoint(const Vector3& p_E, const Vector3& eta2,
                                         const Vector3& E) noexcept {
  Vector6 eta;
  eta.tail<3>() = eta2;
  eta.head<3>() = p_E - RotationBodyToNed(EulerTrig(eta2)) * E;
  return eta;
}

}  // namespace handy
