#include "handy/model/vehicle_model.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <set>

#include "handy/actuation/thruster_dynamics.h"
#include "handy/common/error.h"
#include "handy/common/plain_products.h"

namespace handy {
namespace {

bool AllFinite(const auto& m) { return m.allFinite(); }

std::string ThrusterKey(size_t k, const Thruster& t, const char* field) {
  std::string key = "thrusters[" + std::to_string(k) + "]";
  if (!t.name.empty()) key += " (" + t.name + ")";
  return key + "." + field;
}

}  // namespace

Matrix6 RigidBodyMassMatrix(double mass, const Vector3& r_G, const Matrix3& inertia_G) {
  // Fossen (2021) eq. (3.44): M_RB = [[m I, -m S(r_G)], [m S(r_G), I_O]] with the
  // parallel-axis inertia about the origin I_O = I_G - m S(r_G)^2 (eq. 3.37).
  const Matrix3 S = Skew(r_G);
  Matrix6 M;
  M.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
  M.topRightCorner<3, 3>() = -mass * S;
  M.bottomLeftCorner<3, 3>() = mass * S;
  M.bottomRightCorner<3, 3>() = inertia_G - mass * S * S;
  return M;
}

Matrix6 CoriolisMatrix(const Matrix6& M, const Vector6& nu) {
  const Vector6 ab = M * nu;
  Matrix6 C = Matrix6::Zero();
  C.topRightCorner<3, 3>() = -Skew(ab.head<3>());
  C.bottomLeftCorner<3, 3>() = -Skew(ab.head<3>());
  C.bottomRightCorner<3, 3>() = -Skew(ab.tail<3>());
  return C;
}

void ValidateVehicleParams(const VehicleParams& p, VehicleRole role) {
  if (!std::isfinite(p.mass) || !(p.mass > 0.0)) {
    throw ConfigError("mass", fmt::format("expected a positive finite mass [kg], got {}", p.mass));
  }
  if (!AllFinite(p.r_G)) throw ConfigError("center_of_gravity", "expected finite coordinates");
  if (!AllFinite(p.r_B)) throw ConfigError("center_of_buoyancy", "expected finite coordinates");
  if (!AllFinite(p.inertia_G)) throw ConfigError("inertia", "expected finite values");
  if ((p.inertia_G - p.inertia_G.transpose()).norm() > 1e-9 * (1.0 + p.inertia_G.norm())) {
    throw ConfigError("inertia", "the inertia matrix must be symmetric");
  }
  {
    Eigen::SelfAdjointEigenSolver<Matrix3> es(p.inertia_G);
    if (!(es.eigenvalues().minCoeff() > 0.0)) {  // NaN (an overflowing matrix) fails too
      throw ConfigError("inertia", fmt::format("the inertia matrix must be positive definite "
                                               "(smallest eigenvalue {})",
                                               es.eigenvalues().minCoeff()));
    }
  }
  if (!AllFinite(p.added_mass)) throw ConfigError("added_mass", "expected finite values");
  {
    const Matrix6& A = p.added_mass_off_diagonal;
    if (!AllFinite(A)) throw ConfigError("added_mass", "expected finite values");
    if (!A.diagonal().isZero(0.0)) {
      throw ConfigError("added_mass",
                        "the off-diagonal part must have a zero diagonal (the diagonal is "
                        "X_udot..N_rdot)");
    }
    // Symmetric, as Fossen's parametrisation of C_A from M_A requires (Thm 3.2).
    if ((A - A.transpose()).norm() > 1e-9 * (1.0 + A.norm())) {
      throw ConfigError("added_mass", "the added-mass matrix must be symmetric");
    }
  }
  if (!AllFinite(p.linear_damping)) throw ConfigError("damping.linear", "expected finite values");
  if (!AllFinite(p.quadratic_damping))
    throw ConfigError("damping.quadratic", "expected finite values");
  for (int i = 0; i < 6; ++i) {
    if (!(p.linear_damping(i) <= 0.0)) {
      throw ConfigError("damping.linear",
                        fmt::format("coefficients are Fossen's X_u..N_r and must be <= 0 "
                                    "(dissipative); got {} for {}",
                                    p.linear_damping(i), kDofNames[i]));
    }
    if (!(p.quadratic_damping(i) <= 0.0)) {
      throw ConfigError("damping.quadratic",
                        fmt::format("coefficients are Fossen's X_uu..N_rr and must be <= 0 "
                                    "(dissipative); got {} for {}",
                                    p.quadratic_damping(i), kDofNames[i]));
    }
  }
  if (!std::isfinite(p.weight) || !(p.weight >= 0.0))
    throw ConfigError("weight", "expected a finite weight >= 0 [N]");
  if (!std::isfinite(p.buoyancy) || !(p.buoyancy >= 0.0))
    throw ConfigError("buoyancy", "expected a finite buoyancy >= 0 [N]");
  const Matrix6 M = RigidBodyMassMatrix(p.mass, p.r_G, p.inertia_G) -
                    Matrix6(p.added_mass.asDiagonal()) - p.added_mass_off_diagonal;
  if (!M.allFinite()) {
    throw ConfigError("mass",
                      "the mass matrix M = M_RB + M_A overflows (its entries are not finite: "
                      "mass, inertia, centre of gravity or added mass too large)");
  }
  Eigen::SelfAdjointEigenSolver<Matrix6> es(M);
  if (!(es.eigenvalues().minCoeff() > 0.0)) {  // NaN eigenvalues fail too
    throw ConfigError("added_mass",
                      fmt::format("the mass matrix M = M_RB + M_A is not positive definite "
                                  "(smallest eigenvalue {}); added-mass coefficients "
                                  "X_udot..N_rdot are usually <= 0",
                                  es.eigenvalues().minCoeff()));
  }
  if (p.thrusters.empty()) throw ConfigError("thrusters", "a vehicle needs at least one thruster");
  if (p.thrusters.size() > static_cast<size_t>(kMaxThrusters)) {
    throw ConfigError("thrusters",
                      "at most " + std::to_string(kMaxThrusters) + " thrusters are supported");
  }
  std::set<std::string> names;
  for (size_t k = 0; k < p.thrusters.size(); ++k) {
    const Thruster& t = p.thrusters[k];
    if (!names.insert(t.name).second) {  // the timeseries column F_<name> must be unique
      throw ConfigError(ThrusterKey(k, t, "name"), "duplicate thruster name '" + t.name + "'");
    }
    if (!AllFinite(t.position))
      throw ConfigError(ThrusterKey(k, t, "position"), "expected finite coordinates");
    if (!AllFinite(t.direction) || t.direction.norm() < 1e-9) {
      throw ConfigError(ThrusterKey(k, t, "direction"),
                        "expected a finite, non-zero direction vector");
    }
    if (std::isnan(t.min_force) || std::isnan(t.max_force)) {
      throw ConfigError(ThrusterKey(k, t, "min"), "limits must be numbers (NaN given)");
    }
    if (!(t.min_force <= t.max_force)) {
      throw ConfigError(ThrusterKey(k, t, "min"),
                        fmt::format("min ({}) is greater than max ({})", t.min_force, t.max_force));
    }
    for (size_t j = 0; j < k; ++j) {
      const Thruster& o = p.thrusters[j];
      if ((o.position - t.position).norm() < 1e-9 &&
          (o.direction.normalized() - t.direction.normalized()).norm() < 1e-9) {
        throw ConfigError(ThrusterKey(k, t, "position"),
                          "duplicate of thruster " + std::to_string(j) +
                              (o.name.empty() ? std::string() : " (" + o.name + ")") +
                              ": same position and direction");
      }
    }
  }
  ValidateThrusterResponse(p.thrusters);
  if (role == VehicleRole::kController &&
      ActuatedDofs(ConfigurationMatrix(p.thrusters)).sum() == 0.0) {
    throw ConfigError("thrusters",
                      "the thrusters actuate no DOF independently (every unit wrench "
                      "is outside the range of B)");
  }
}

VehicleModel::VehicleModel(VehicleParams params, VehicleRole role) : params_(std::move(params)) {
  ValidateVehicleParams(params_, role);
  M_RB_ = RigidBodyMassMatrix(params_.mass, params_.r_G, params_.inertia_G);
  M_A_ = -Matrix6(params_.added_mass.asDiagonal());
  if (!params_.added_mass_off_diagonal.isZero(0.0)) M_A_ -= params_.added_mass_off_diagonal;
  M_ = M_RB_ + M_A_;
  M_inv_ = M_.inverse();
  B_ = ConfigurationMatrix(params_.thrusters);
  net_weight_ = params_.weight - params_.buoyancy;
  restoring_moment_ = params_.weight * params_.r_G - params_.buoyancy * params_.r_B;
}

Vector6 VehicleModel::CoriolisAddedMass(const Vector6& nu) const noexcept {
  Vector6 f = CoriolisForce(M_A_, nu);
  if (!params_.munk_moment) {
    // Drop v x (M_A11 v + M_A12 w), the added-mass moment of the linear velocity.
    const Vector6 ab = M_A_ * nu;
    f.tail<3>() -= nu.head<3>().cross(ab.head<3>());
  }
  return f;
}

Vector6 VehicleModel::Acceleration(const Vector6& eta, const Vector6& nu, const Vector6& tau,
                                   const Vector3& current_ned) const noexcept {
  const EulerTrig c(eta.tail<3>());
  const Vector6 g = Restoring(c);
  if (current_ned.isZero(0.0)) {
    return M_inv_ * (tau - Coriolis(nu) - Damping(nu) - g);
  }
  // Relative velocity for a constant irrotational current (Fossen 2021, section 10.3).
  const Vector3 vc_body = RotationBodyToNed(c).transpose() * current_ned;
  Vector6 nu_r = nu;
  nu_r.head<3>() -= vc_body;
  Vector6 nu_c_dot = Vector6::Zero();
  nu_c_dot.head<3>() = -nu.tail<3>().cross(vc_body);
  return M_inv_ * (tau - CoriolisRigidBody(nu) - CoriolisAddedMass(nu_r) - Damping(nu_r) - g +
                   M_A_ * nu_c_dot);
}

Vector6 VehicleModel::AccelerationFromRotation(const Matrix3& R, const Vector6& nu,
                                               const Vector6& tau,
                                               const Vector3& current_ned) const noexcept {
  const Vector6 g = RestoringFromRotation(R);
  if (current_ned.isZero(0.0)) return M_inv_ * (tau - Coriolis(nu) - Damping(nu) - g);
  // As above (Fossen 2021, section 10.3), with R in place of J1.
  const Vector3 vc_body = R.transpose() * current_ned;
  Vector6 nu_r = nu;
  nu_r.head<3>() -= vc_body;
  Vector6 nu_c_dot = Vector6::Zero();
  nu_c_dot.head<3>() = -nu.tail<3>().cross(vc_body);
  return M_inv_ * (tau - CoriolisRigidBody(nu) - CoriolisAddedMass(nu_r) - Damping(nu_r) - g +
                   M_A_ * nu_c_dot);
}

// flatten: the Eigen path (a current, or the Munk moment off) with everything it calls inlined,
// Eigen's product assignments too (GCC otherwise left M⁻¹ (...) out of line).
[[gnu::flatten]] Vector12 VehicleModel::StateDerivative(const Vector12& x, const EulerTrig& c,
                                                        const Vector6& tau,
                                                        const Vector3& current_ned) const noexcept {
  Vector12 dx;
  if (!current_ned.isZero(0.0) || !params_.munk_moment) {  // the Eigen expressions themselves
    const Vector6 eta = x.head<6>(), nu = x.tail<6>();
    dx.head<6>() = EtaDot(c, nu);
    if (current_ned.isZero(0.0)) {
      dx.tail<6>() = M_inv_ * (tau - Coriolis(nu) - Damping(nu) - Restoring(c));
    } else {
      dx.tail<6>() = Acceleration(eta, nu, tau, current_ned);
    }
    return dx;
  }
  // The same on plain doubles (include/handy/common/plain_products.h): the same bits, faster.
  const double* nu = x.data() + 6;
  double* out = dx.data();
  // eta_dot = J(eta) nu (paper eq. 1): J1 as RotationBodyToNed, J2 as EulerRateMatrix.
  const double J1[9] = {c.cpsi * c.cth,
                        -c.spsi * c.cphi + c.cpsi * c.sth * c.sphi,
                        c.spsi * c.sphi + c.cpsi * c.cphi * c.sth,  //
                        c.spsi * c.cth,
                        c.cpsi * c.cphi + c.sphi * c.sth * c.spsi,
                        -c.cpsi * c.sphi + c.sth * c.spsi * c.cphi,  //
                        -c.sth,
                        c.cth * c.sphi,
                        c.cth * c.cphi};
  plain::Product3(J1, nu, out);
  const double sec = 1.0 / c.cth;
  const double tth = c.sth * sec;
  const double J2[9] = {1.0, c.sphi * tth, c.cphi * tth,  //
                        0.0, c.cphi,       -c.sphi,       //
                        0.0, c.sphi * sec, c.cphi * sec};
  plain::Product3(J2, nu + 3, out + 3);
  // nu_dot = M⁻¹ (tau - C(nu) nu - D(nu) nu - g) (paper eq. 7).
  double C[6], D[6], g[6], r[6];
  PlainForces(nu, c, C, D, g);
  for (int i = 0; i < 6; ++i) r[i] = ((tau(i) - C[i]) - D[i]) - g[i];
  plain::Product6(M_inv_.data(), r, out + 6);
  return dx;
}

double VehicleModel::Energy(const Vector6& eta, const Vector6& nu) const noexcept {
  const Matrix3 R = RotationBodyToNed(EulerTrig(eta.tail<3>()));
  const double z_G = eta(2) + (R * params_.r_G).z();
  const double z_B = eta(2) + (R * params_.r_B).z();
  return 0.5 * nu.dot(M_ * nu) - params_.weight * z_G + params_.buoyancy * z_B;
}

}  // namespace handy
