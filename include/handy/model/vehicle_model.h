// The vehicle model of paper eq. (7), M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau, with an
// optional constant irrotational ocean current (relative velocity, Fossen 2021 section 10.3).
//
// VehicleParams holds what a vehicle file says; VehicleModel is built from it once (checks,
// matrices, inverse) and is immutable afterwards, so one model serves any number of
// simulations and threads. Every evaluation function is noexcept and allocation-free.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "handy/actuation/thrusters.h"
#include "handy/common/plain_products.h"
#include "handy/common/types.h"
#include "handy/kinematics/kinematics.h"

namespace handy {

struct VehicleParams {
  std::string name = "vehicle";
  double mass = 0.0;                     ///< [kg]
  Vector3 r_G = Vector3::Zero();         ///< [m] centre of gravity in the body frame
  Vector3 r_B = Vector3::Zero();         ///< [m] centre of buoyancy in the body frame
  Matrix3 inertia_G = Matrix3::Zero();   ///< [kg m^2] rigid-body inertia about the CG
  Vector6 added_mass = Vector6::Zero();  ///< Fossen's X_udot..N_rdot (usually <= 0), M_A's diagonal
  /// The off-diagonal added-mass derivatives (Fossen 2021, eq. 6.42: e.g. Y_rdot = N_vdot),
  /// symmetric with a zero diagonal: M_A = -(diag(added_mass) + added_mass_off_diagonal).
  Matrix6 added_mass_off_diagonal = Matrix6::Zero();
  Vector6 linear_damping = Vector6::Zero();     ///< X_u..N_r (<= 0): D_l nu = -diag(.) nu
  Vector6 quadratic_damping = Vector6::Zero();  ///< X_uu..N_rr (<= 0): -diag(.) nu|nu|
  double weight = 0.0;                          ///< [N] W = m g
  double buoyancy = 0.0;                        ///< [N] B = rho V g
  /// Keep the added-mass Coriolis moment v x (M_A v) (the Munk moment). MSS zeroes it for its
  /// torpedo models; handy keeps it by default (docs/conventions.md section 3).
  bool munk_moment = true;
  std::vector<Thruster> thrusters;
};

/// What a vehicle is built for. A controller's vehicle needs a DOF its thrusters actuate
/// independently (h_OB of the paper's Algorithm 1); a plant's thrusters may be any layout (a
/// tilted thruster couples DOFs), so the plant's vehicle skips that check.
enum class VehicleRole { kController, kPlant };

/// Throws std::invalid_argument naming the field when the parameters are not physical:
/// negative or non-finite mass, inertia not symmetric positive definite, the off-diagonal
/// added mass not symmetric or with a diagonal, M not positive definite, non-finite values, bad
/// thrusters (zero or non-finite direction, min > max, a time constant < 0, a rate limit <= 0,
/// a dead band < 0, duplicate names, more than kMaxThrusters, nothing actuated independently
/// (VehicleRole::kController only).
void ValidateVehicleParams(const VehicleParams& p, VehicleRole role = VehicleRole::kController);

/// Rigid-body mass matrix about the body origin with the CG offset (Fossen 2021, eq. 3.44).
Matrix6 RigidBodyMassMatrix(double mass, const Vector3& r_G, const Matrix3& inertia_G);

/// Coriolis-centripetal force C(nu) nu for a symmetric mass matrix M, in Fossen's
/// parametrisation from the mass matrix (Fossen 2021, Thm 3.2 / eq. 6.43):
/// C(nu) = [[0, -skew(a)], [-skew(a), -skew(b)]] with [a; b] = M nu, so
/// C(nu) nu = [w x a; v x a + w x b]. Works for M_RB, M_A, or their sum.
HANDY_STEP_INLINE Vector6 CoriolisForce(const Matrix6& M, const Vector6& nu) noexcept {
  const Vector6 ab = M * nu;
  const Vector3 v = nu.head<3>(), w = nu.tail<3>();
  const Vector3 a = ab.head<3>(), b = ab.tail<3>();
  Vector6 f;
  f.head<3>() = w.cross(a);
  f.tail<3>() = v.cross(a) + w.cross(b);
  return f;
}

/// The matrix C(nu) itself (for tests and analysis; the step uses CoriolisForce).
Matrix6 CoriolisMatrix(const Matrix6& M, const Vector6& nu);

class VehicleModel {
 public:
  VehicleModel() = default;
  /// Validates (throws std::invalid_argument) and builds the matrices.
  explicit VehicleModel(VehicleParams params, VehicleRole role = VehicleRole::kController);

  const VehicleParams& params() const noexcept { return params_; }
  const Matrix6& M_RB() const noexcept { return M_RB_; }
  const Matrix6& M_A() const noexcept { return M_A_; }
  const Matrix6& M() const noexcept { return M_; }
  const Matrix6& M_inv() const noexcept { return M_inv_; }
  const ConfigMatrix& B() const noexcept { return B_; }
  int num_thrusters() const noexcept { return static_cast<int>(B_.cols()); }

  /// C(nu) nu = C_RB(nu) nu + C_A(nu) nu (paper eq. 7; Munk moment per params).
  HANDY_STEP_INLINE Vector6 Coriolis(const Vector6& nu) const noexcept {
    if (params_.munk_moment) return CoriolisForce(M_, nu);  // C is linear in M
    return CoriolisRigidBody(nu) + CoriolisAddedMass(nu);
  }
  /// C_RB(nu) nu and C_A(nu) nu separately (the current enters only the added-mass part).
  Vector6 CoriolisRigidBody(const Vector6& nu) const noexcept { return CoriolisForce(M_RB_, nu); }
  Vector6 CoriolisAddedMass(const Vector6& nu) const noexcept;
  /// D(nu) nu = -diag(linear) nu - diag(quadratic) nu|nu| (Table 1's quadratic terms).
  HANDY_STEP_INLINE Vector6 Damping(const Vector6& nu) const noexcept {
    return -(params_.linear_damping.array() * nu.array() +
             params_.quadratic_damping.array() * nu.array() * nu.array().abs())
                .matrix();
  }
  /// g(eta), restoring forces and moments of weight and buoyancy (Fossen 2021, eq. 4.6).
  HANDY_STEP_INLINE Vector6 Restoring(const EulerTrig& c) const noexcept {
    const double n = net_weight_;          // W - B [N]
    const Vector3& m = restoring_moment_;  // W r_G - B r_B [N m]
    Vector6 g;  // entry by entry, not `g << ...` (see Matrix3FromRows, kinematics.h)
    g(0) = n * c.sth;
    g(1) = -n * c.cth * c.sphi;
    g(2) = -n * c.cth * c.cphi;
    g(3) = -m.y() * c.cth * c.cphi + m.z() * c.cth * c.sphi;
    g(4) = m.z() * c.sth + m.x() * c.cth * c.cphi;
    g(5) = -m.x() * c.cth * c.sphi - m.y() * c.sth;
    return g;
  }
  /// C(nu) nu, D(nu) nu and g(eta) into C, D, g on plain doubles, the bits of Coriolis,
  /// Damping and Restoring (include/handy/common/plain_products.h says why); with the Munk
  /// moment on only (C = CoriolisForce(M, nu)): check params().munk_moment first.
  HANDY_STEP_INLINE void PlainForces(const double* nu, const EulerTrig& c, double* C, double* D,
                                     double* g) const noexcept {
    // C(nu) nu = [w x a; v x a + w x b], [a; b] = M nu (CoriolisForce, Fossen 2021 Thm 3.2).
    double ab[6], va[3], wb[3];
    plain::Product6(M_.data(), nu, ab);
    plain::Cross3(nu + 3, ab, C);
    plain::Cross3(nu, ab, va);
    plain::Cross3(nu + 3, ab + 3, wb);
    for (int i = 0; i < 3; ++i) C[3 + i] = va[i] + wb[i];
    for (int i = 0; i < 6; ++i) {  // as Damping
      D[i] = -(params_.linear_damping(i) * nu[i] +
               params_.quadratic_damping(i) * nu[i] * std::abs(nu[i]));
    }
    const double n = net_weight_;  // as Restoring (Fossen 2021, eq. 4.6)
    const Vector3& m = restoring_moment_;
    g[0] = n * c.sth;
    g[1] = -n * c.cth * c.sphi;
    g[2] = -n * c.cth * c.cphi;
    g[3] = -m.y() * c.cth * c.cphi + m.z() * c.cth * c.sphi;
    g[4] = m.z() * c.sth + m.x() * c.cth * c.cphi;
    g[5] = -m.x() * c.cth * c.sphi - m.y() * c.sth;
  }
  Vector6 Restoring(const Vector6& eta) const noexcept {
    return Restoring(EulerTrig(eta.tail<3>()));
  }
  /// The same from the rotation R (body to NED) itself: with k = Rᵀ e_z, the body-frame down
  /// direction, g = -[(W - B) k; (W r_G - B r_B) x k] (Fossen 2021, eq. 4.6 before it is written
  /// out in Euler angles); for the quaternion plant, which has no Euler angles to give.
  Vector6 RestoringFromRotation(const Matrix3& R) const noexcept {
    const Vector3 k = R.row(2).transpose();
    Vector6 g;
    g.head<3>() = -net_weight_ * k;
    g.tail<3>() = -restoring_moment_.cross(k);
    return g;
  }

  /// nu_dot from paper eq. (7) with the current v_c (NED, constant, irrotational):
  /// M_RB nu_dot + C_RB(nu) nu + M_A nu_r_dot + C_A(nu_r) nu_r + D(nu_r) nu_r + g = tau,
  /// nu_r = nu - [J1ᵀ v_c; 0], nu_r_dot = nu_dot + [w x v_c_body; 0].
  Vector6 Acceleration(const Vector6& eta, const Vector6& nu, const Vector6& tau,
                       const Vector3& current_ned) const noexcept;
  /// The same with the attitude given by R (body to NED): the quaternion plant's.
  Vector6 AccelerationFromRotation(const Matrix3& R, const Vector6& nu, const Vector6& tau,
                                   const Vector3& current_ned) const noexcept;

  /// State derivative x_dot = [J(eta) nu; nu_dot] for x = [eta; nu].
  Vector12 StateDerivative(const Vector12& x, const Vector6& tau,
                           const Vector3& current_ned) const noexcept {
    return StateDerivative(x, EulerTrig(x.segment<3>(3)), tau, current_ned);
  }
  /// The same with the sines and cosines of x's Euler angles already computed.
  Vector12 StateDerivative(const Vector12& x, const EulerTrig& c, const Vector6& tau,
                           const Vector3& current_ned) const noexcept;

  /// Mechanical energy 0.5 nuᵀ M nu + potential of weight and buoyancy (for tests):
  /// V = -W z_G + B z_B in NED (z down), so dV/dt = nuᵀ g(eta).
  double Energy(const Vector6& eta, const Vector6& nu) const noexcept;

 private:
  VehicleParams params_;
  Matrix6 M_RB_ = Matrix6::Zero(), M_A_ = Matrix6::Zero(), M_ = Matrix6::Zero(),
          M_inv_ = Matrix6::Zero();
  ConfigMatrix B_;
  double net_weight_ = 0.0;                     // W - B, for g(eta)
  Vector3 restoring_moment_ = Vector3::Zero();  // W r_G - B r_B, for g(eta)
};

}  // namespace handy
