// Kinematics of paper section 2.2 (eqs. 1-6, 16): identities on random states and the time
// derivatives against central differences along the motion eta_dot = J(eta) nu.
#include "handy/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "handy/common/angles.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

using testing::Rng;

constexpr int kSamples = 500;
// Central difference step: truncation O(h^2 |f'''|) ~ 1e-10 for the O(1) derivatives here,
// round-off O(eps |f| / h) ~ 1e-11; the tolerance leaves a factor of 100 over both.
constexpr double kH = 1e-5;
constexpr double kFdTol = 1e-8;

template <class F>
auto CentralDifference(F f, const Vector6& eta, const Vector6& eta_dot) {
  // .eval(): return a value, not an expression over the temporaries of f.
  return ((f(Vector6(eta + kH * eta_dot)) - f(Vector6(eta - kH * eta_dot))) / (2.0 * kH)).eval();
}

TEST(Kinematics, RotationIsOrthonormalWithDeterminantOne) {
  Rng rng(1);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const Matrix3 R = KinematicMatrix(eta).topLeftCorner<3, 3>();
    EXPECT_LT((R.transpose() * R - Matrix3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
}

TEST(Kinematics, RotationIsZyxEulerComposition) {
  // J1 = Rz(psi) Ry(theta) Rx(phi) (Fossen 2021 eq. 2.18; docs/conventions.md section 1).
  Rng rng(2);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const Matrix3 expected =
        (Eigen::AngleAxisd(eta(5), Vector3::UnitZ()) * Eigen::AngleAxisd(eta(4), Vector3::UnitY()) *
         Eigen::AngleAxisd(eta(3), Vector3::UnitX()))
            .toRotationMatrix();
    EXPECT_LT((RotationBodyToNed(EulerTrig(eta.tail<3>())) - expected).norm(), 1e-14);
  }
}

TEST(Kinematics, InversesAreInverses) {
  Rng rng(3);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const EulerTrig c(eta.tail<3>());
    // |theta| < 1.2 keeps 1/cos(theta) < 2.8, so products stay within a few eps.
    EXPECT_LT((KinematicMatrix(c) * KinematicMatrixInverse(c) - Matrix6::Identity()).norm(), 1e-13);
    EXPECT_LT((KinematicMatrixInverse(c) * KinematicMatrix(c) - Matrix6::Identity()).norm(), 1e-13);
    EXPECT_LT((EulerRateMatrix(c) * EulerRateMatrixInverse(c) - Matrix3::Identity()).norm(), 1e-13);
    const Vector3 E = rng.Vec3(-1.0, 1.0);
    EXPECT_EQ(TrackingTransform(E) * TrackingTransformInverse(E), Matrix6::Identity());
  }
}

TEST(Kinematics, EulerRateMatrixMapsBodyRatesToEulerRates) {
  // J2 of eq. (2c): the angular velocity from Euler rates, omega = phi_dot i + theta_dot j' +
  // psi_dot k'', expressed in the body frame, must give back the rates.
  Rng rng(4);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const Vector3 rates = rng.Vec3(-1.0, 1.0);
    const Matrix3 Rx = Eigen::AngleAxisd(eta(3), Vector3::UnitX()).toRotationMatrix();
    const Matrix3 Ry = Eigen::AngleAxisd(eta(4), Vector3::UnitY()).toRotationMatrix();
    const Vector3 omega_body = Vector3::UnitX() * rates(0) +
                               Rx.transpose() * Vector3::UnitY() * rates(1) +
                               Rx.transpose() * Ry.transpose() * Vector3::UnitZ() * rates(2);
    EXPECT_LT((EulerRateMatrix(EulerTrig(eta.tail<3>())) * omega_body - rates).norm(), 1e-13);
  }
}

TEST(Kinematics, KinematicMatrixDotMatchesCentralDifference) {
  Rng rng(5);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const Vector6 nu = rng.Vec6(-1.0, 1.0);
    const EulerTrig c(eta.tail<3>());
    const Vector6 eta_dot = KinematicMatrix(c) * nu;
    const Matrix6 fd =
        CentralDifference([](const Vector6& e) { return KinematicMatrix(e); }, eta, eta_dot);
    EXPECT_LT((KinematicMatrixDot(c, nu) - fd).norm(), kFdTol) << "sample " << n;
    const Matrix6 fd_inv = CentralDifference(
        [](const Vector6& e) { return KinematicMatrixInverse(EulerTrig(e.tail<3>())); }, eta,
        eta_dot);
    EXPECT_LT((KinematicMatrixInverseDot(c, nu) - fd_inv).norm(), kFdTol) << "sample " << n;
    // d(J⁻¹)/dt = -J⁻¹ J_dot J⁻¹ (docs/conventions.md section 2).
    const Matrix6 Ji = KinematicMatrixInverse(c);
    EXPECT_LT((KinematicMatrixInverseDot(c, nu) + Ji * KinematicMatrixDot(c, nu) * Ji).norm(),
              1e-12);
  }
}

TEST(Kinematics, EulerRateMatrixDotsMatchCentralDifference) {
  Rng rng(6);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const Vector6 nu = rng.Vec6(-1.0, 1.0);
    const EulerTrig c(eta.tail<3>());
    const Vector6 eta_dot = KinematicMatrix(c) * nu;
    const Matrix3 fd = CentralDifference(
        [](const Vector6& e) { return EulerRateMatrix(EulerTrig(e.tail<3>())); }, eta, eta_dot);
    EXPECT_LT((EulerRateMatrixDot(c, eta_dot(3), eta_dot(4)) - fd).norm(), kFdTol);
    const Matrix3 fd_inv = CentralDifference(
        [](const Vector6& e) { return EulerRateMatrixInverse(EulerTrig(e.tail<3>())); }, eta,
        eta_dot);
    EXPECT_LT((EulerRateMatrixInverseDot(c, eta_dot(3), eta_dot(4)) - fd_inv).norm(), kFdTol);
  }
}

TEST(Kinematics, TrackingPointVelocityMatchesCentralDifferenceOfPose) {
  Rng rng(7);
  for (int n = 0; n < kSamples; ++n) {
    const Vector6 eta = rng.Pose();
    const Vector6 nu = rng.Vec6(-1.0, 1.0);
    const Vector3 E = rng.Vec3(-0.5, 0.5);
    const EulerTrig c(eta.tail<3>());
    const Vector6 eta_dot = KinematicMatrix(c) * nu;
    const Vector6 fd = CentralDifference(
        [&E](const Vector6& e) { return TrackingPointPose(e, EulerTrig(e.tail<3>()), E); }, eta,
        eta_dot);
    EXPECT_LT((TrackingPointVelocity(c, E, nu) - fd).norm(), kFdTol) << "sample " << n;
    // And it is J T nu (eqs. 1 and 3).
    EXPECT_LT(
        (TrackingPointVelocity(c, E, nu) - KinematicMatrix(c) * TrackingTransform(E) * nu).norm(),
        1e-13);
  }
}

TEST(Kinematics, BodyPoseFromTrackingPointPutsEWhereAsked) {
  Rng rng(8);
  for (int n = 0; n < kSamples; ++n) {
    const Vector3 p_E = rng.Vec3(-5.0, 5.0);
    const Vector3 eta2 = rng.Pose().tail<3>();
    const Vector3 E = rng.Vec3(-0.5, 0.5);
    const Vector6 eta = BodyPoseFromTrackingPoint(p_E, eta2, E);
    const Vector6 eta_E = TrackingPointPose(eta, EulerTrig(eta2), E);
    EXPECT_LT((eta_E.head<3>() - p_E).norm(), 1e-14);
    EXPECT_EQ(eta_E.tail<3>(), eta2);
  }
}

TEST(Kinematics, SkewAndPaperS) {
  Rng rng(9);
  for (int n = 0; n < kSamples; ++n) {
    const Vector3 a = rng.Vec3(-2.0, 2.0), b = rng.Vec3(-2.0, 2.0);
    EXPECT_LT((Skew(a) * b - a.cross(b)).norm(), 1e-15);
    // The paper's S of eq. (5) is -skew: S(E) nu2 = nu2 x E.
    EXPECT_LT((PaperS(a) * b - b.cross(a)).norm(), 1e-15);
  }
  // Eq. (6) written out for E = [ex, 0, ez].
  const double ex = 0.2, ez = 0.3;
  Matrix3 eq6;
  eq6 << 0, ez, 0, -ez, 0, ex, 0, -ex, 0;
  EXPECT_EQ(PaperS(Vector3(ex, 0.0, ez)), eq6);
}

TEST(Kinematics, SsaRangeAndCongruence) {
  Rng rng(10);
  for (int n = 0; n < 5000; ++n) {
    const double a = rng.Uniform(-100.0, 100.0);
    const double w = Ssa(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    // ssa(a) = a mod 2 pi: the difference is an integer number of turns (up to the rounding
    // of a + pi, |a| < 100 gives a few 1e-14).
    const double turns = (a - w) / (2.0 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-13) << "a = " << a;
  }
  for (int n = 0; n < 1000; ++n) {
    const double a = rng.Uniform(-3.14, 3.14);
    EXPECT_NEAR(Ssa(a), a, 1e-15);  // already in range: unchanged
  }
  EXPECT_EQ(Ssa(kPi), -kPi);  // half-open interval [-pi, pi)
  EXPECT_EQ(Ssa(-kPi), -kPi);
  EXPECT_NEAR(Ssa(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(Ssa(-3.0 * kPi / 2.0), kPi / 2.0, 1e-15);
}

TEST(Kinematics, InverseTrackingTransformIsEq16) {
  // nu_c = T⁻¹ nu~_E written out component-wise, eq. (16), for E = [ex, 0, ez].
  Rng rng(11);
  for (int n = 0; n < kSamples; ++n) {
    const double ex = rng.Uniform(-1.0, 1.0), ez = rng.Uniform(-1.0, 1.0);
    const Vector6 nt = rng.Vec6(-2.0, 2.0);
    const double u = nt(0), v = nt(1), w = nt(2), p = nt(3), q = nt(4), r = nt(5);
    Vector6 eq16;
    eq16 << u - ez * q,       // (16a)
        v + ez * p - ex * r,  // (16b)
        w + ex * q,           // (16c)
        p, q, r;              // (16d-f)
    EXPECT_LT((TrackingTransformInverse(Vector3(ex, 0.0, ez)) * nt - eq16).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace handy

namespace handy {
namespace {

// Unit quaternions (Fossen 2021 section 2.2.2), checked against the Euler-angle forms they
// replace in the quaternion plant: R(q(Theta)) = J1(Theta), the Euler angles read back from R,
// and q_dot = T_q(q) omega against the central difference of q(Theta(t)) with Theta_dot = J2 omega.
TEST(Quaternion, RotationOfTheEulerQuaternionIsJ1) {
  Rng rng(7);
  for (int k = 0; k < 500; ++k) {
    const Vector3 angles = rng.Pose().tail<3>();
    const Vector4 q = QuaternionFromEuler(angles);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_GE(q(0), 0.0);
    const Matrix3 J1 = RotationBodyToNed(EulerTrig(angles));
    ASSERT_LT((RotationFromQuaternion(q) - J1).cwiseAbs().maxCoeff(), 1e-15) << angles.transpose();
  }
}

TEST(Quaternion, EulerAnglesReadBackFromTheRotation) {
  Rng rng(8);
  for (int k = 0; k < 500; ++k) {
    const Vector3 angles{rng.Uniform(-3.1, 3.1), rng.Uniform(-1.5, 1.5), rng.Uniform(-3.1, 3.1)};
    const Vector3 back = EulerFromRotation(RotationBodyToNed(EulerTrig(angles)));
    ASSERT_LT((back - angles).cwiseAbs().maxCoeff(), 1e-12) << angles.transpose();
  }
  // At pitch -90 deg exactly, roll and yaw are one angle (gimbal lock): the rotation read back
  // is the same rotation, and pitch is -90 deg.
  const Vector3 locked(0.3, -kPi / 2, 0.2);
  const Matrix3 R = RotationBodyToNed(EulerTrig(locked));
  const Vector3 back = EulerFromRotation(R);
  EXPECT_NEAR(back.y(), -kPi / 2, 1e-7);
  EXPECT_LT((RotationBodyToNed(EulerTrig(back)) - R).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Quaternion, RateMatchesCentralDifferenceAlongTheEulerMotion) {
  Rng rng(9);
  for (int k = 0; k < 500; ++k) {
    // |angles| < 1 rad keeps q(0) > 0.5 on both sides of the difference (no sign flip).
    const Vector3 angles = rng.Vec3(-1.0, 1.0);
    const Vector3 w = rng.Vec3(-1.0, 1.0);
    const Vector3 angles_dot = EulerRateMatrix(EulerTrig(angles)) * w;  // eq. (2c)
    const Vector4 q = QuaternionFromEuler(angles);
    const Vector4 fd = (QuaternionFromEuler(angles + kH * angles_dot) -
                        QuaternionFromEuler(angles - kH * angles_dot)) /
                       (2.0 * kH);
    const Vector4 q_dot = QuaternionRate(q, w);
    ASSERT_LT((q_dot - fd).cwiseAbs().maxCoeff(), kFdTol) << angles.transpose();
    EXPECT_NEAR(q.dot(q_dot), 0.0, 1e-15);  // the rate keeps |q| = 1
  }
}

}  // namespace
}  // namespace handy
