#include "handy/control/sliding_mode_controller.h"

#include <cmath>
#include <string>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/control/los_controller.h"  // ActuatedInverseInertia, kBaselineActuated
#include "handy/kinematics/kinematics.h"

namespace handy {
namespace {

// Saturation sat(x) = x inside [-1, 1], sign(x) outside (the boundary-layer switching function).
double Sat(double x) noexcept { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

}  // namespace

SmcYawSurface YawSurfaceByPolePlacement(double omega, double U, double x_E, double c_v) {
  RequireNumber("yaw_pole", omega, Positive("rad/s"));
  RequireNumber("design_speed", U, Positive("m/s"));
  SmcYawSurface s;
  s.c_v = c_v;
  const double a = 1.0 + c_v * x_E;
  if (!(a > 0.0)) {
    throw ConfigError("yaw_cv",
                      "expected 1 + c_v x_E > 0 (otherwise G is singular or the surface unstable)");
  }
  s.c_I = a * omega * omega * omega / U;
  s.c_y = (3.0 * a * omega * omega - s.c_I * x_E) / U;
  s.c_psi = 3.0 * a * omega - c_v * U - s.c_y * x_E;
  if (!(s.c_psi > 0.0)) {
    throw ConfigError("yaw_pole",
                      "the triple pole at -omega gives c_psi <= 0 for this c_v and speed: lower "
                      "yaw_cv or yaw_pole (baselines.md section 2.3)");
  }
  return s;
}

void ValidateSmcParams(const SmcParams& p) { ValidateFields(p); }

SlidingModeController::SlidingModeController(std::shared_ptr<const VehicleModel> model,
                                             const SmcParams& p)
    : model_(std::move(model)), params_(p) {
  ValidateSmcParams(params_);
  ActuatedInverseInertia(*model_, "SMC");  // checks the actuated DOFs
  const double c_v =
      params_.yaw_cv > 0.0 ? params_.yaw_cv : params_.yaw_pole / params_.design_speed;
  yaw_ = YawSurfaceByPolePlacement(params_.yaw_pole, params_.design_speed,
                                   params_.tracking_point.x(), c_v);
  for (int j = 0; j < 4; ++j) Minv_Ea_.col(j) = model_->M_inv().col(kBaselineActuated[j]);
  allocator_ = ThrustAllocator(model_->params().thrusters);
}

void SlidingModeController::Surfaces(const ControlInput& in, const Eigen::Vector4d& I,
                                     SmcSurfaces* out) const noexcept {
  const SmcParams& P = params_;
  const Vector3& E = P.tracking_point;
  const EulerTrig c = in.Trig();
  const Matrix3 R = RotationBodyToNed(c);
  const Matrix3 T = EulerRateMatrix(c);
  const Vector3 v1 = in.nu.head<3>(), w = in.nu.tail<3>();
  const Vector3 eta2_dot = T * w;
  const Matrix3 T_dot = EulerRateMatrixDot(c, eta2_dot.x(), eta2_dot.y());

  // Tracking point and its derivatives (baselines.md section 0):
  // p_E_dot = R (v1 + w x E), p_E_ddot = R (w x (v1 + w x E)) + R [I, -skew(E)] nu_dot.
  const Vector3 vE = v1 + w.cross(E);
  const Vector3 p_E = in.eta.head<3>() + R * E;
  const Vector3 p_E_dot = R * vE;
  const Vector3 p_E_ddot_free = R * w.cross(vE);  // part without nu_dot

  const double psi_d = in.ref.eta(5), r_d = in.ref.eta_dot(5), r_d_dot = in.ref.eta_ddot(5);
  const Matrix3 Rzt = Eigen::AngleAxisd(psi_d, Vector3::UnitZ()).toRotationMatrix().transpose();
  const Matrix3 Sr = Skew(Vector3(0, 0, r_d)), Sr_dot = Skew(Vector3(0, 0, r_d_dot));
  const Vector3 dp = p_E - in.ref.eta.head<3>();
  const Vector3 dp_dot = p_E_dot - in.ref.eta_dot.head<3>();
  // e~ = Rzt dp; d(Rzt)/dt = -skew(r_d e3) Rzt (section 2.3).
  const Vector3 e = Rzt * dp;
  const Vector3 e_dot = -Sr * e + Rzt * dp_dot;
  // e_ddot = A_e + J_E nu_dot, J_E = Rzt R [I, -skew(E)].
  const Vector3 A_e = -Sr_dot * e - Sr * e_dot - Sr * (Rzt * dp_dot) +
                      Rzt * (p_E_ddot_free - in.ref.eta_ddot.head<3>());
  Eigen::Matrix<double, 3, 6> J_E;
  J_E.leftCols<3>() = Rzt * R;
  J_E.rightCols<3>() = -(Rzt * R) * Skew(E);

  // Angles: Theta_dot = T w, Theta_ddot = T_dot w + T nu2_dot.
  const Vector3 Theta_ddot_free = T_dot * w;
  const double phi = in.eta(3), phi_dot = eta2_dot.x();
  const double e_psi = Ssa(in.eta(5) - psi_d);
  const double e_psi_dot = eta2_dot.z() - r_d;

  // Lateral terms only once E moves forward (start ramps, section 2.3 "limits").
  const bool lateral = vE.x() > P.min_lateral_speed;
  const double c_v = lateral ? yaw_.c_v : 0.0, c_y = lateral ? yaw_.c_y : 0.0,
               c_I = lateral ? yaw_.c_I : 0.0;
  const double em = P.lateral_saturation;
  const double th = std::tanh(e.y() / em);
  const double f_y = em * th, f_y_prime = 1.0 - th * th;

  const double lx = P.surge_lambda, lz = P.heave_lambda, lp = P.roll_lambda;
  Eigen::Vector4d& s = out->sigma;
  s(0) = e_dot.x() + 2.0 * lx * e.x() + lx * lx * I(0);
  s(1) = e_dot.z() + 2.0 * lz * e.z() + lz * lz * I(1);
  s(2) = phi_dot + 2.0 * lp * phi + lp * lp * I(2);
  s(3) = e_psi_dot + yaw_.c_psi * e_psi + c_v * e_dot.y() + c_y * f_y + c_I * I(3);

  // sigma_dot = A + Lambda nu_dot.
  Eigen::Vector4d A;
  A(0) = A_e.x() + 2.0 * lx * e_dot.x() + lx * lx * e.x();
  A(1) = A_e.z() + 2.0 * lz * e_dot.z() + lz * lz * e.z();
  A(2) = Theta_ddot_free.x() + 2.0 * lp * phi_dot + lp * lp * phi;
  A(3) = Theta_ddot_free.z() - r_d_dot + yaw_.c_psi * e_psi_dot + c_v * A_e.y() +
         c_y * f_y_prime * e_dot.y() + c_I * e.y();
  Eigen::Matrix<double, 4, 6> Lambda = Eigen::Matrix<double, 4, 6>::Zero();
  Lambda.row(0) = J_E.row(0);
  Lambda.row(1) = J_E.row(2);
  Lambda.block<1, 3>(2, 3) = T.row(0);
  Lambda.row(3) = c_v * J_E.row(1);
  Lambda.block<1, 3>(3, 3) += T.row(2);

  // Model nu_dot at tau = 0 (current unknown: nu over ground).
  const Vector6 n = model_->Coriolis(in.nu) + model_->Damping(in.nu) + model_->Restoring(c);
  out->F = A - Lambda * (model_->M_inv() * n);
  out->G = Lambda * Minv_Ea_;
  out->e = e;
  out->e_psi = e_psi;
}

void SlidingModeController::Step(const ControlInput& in, double dt, ControlOutput* out) noexcept {
  SmcSurfaces s;
  Surfaces(in, integral_, &s);
  Eigen::Vector4d v;
  for (int i = 0; i < 4; ++i) {
    v(i) = -s.F(i) - params_.reaching_gain(i) * Sat(s.sigma(i) / params_.boundary_layer(i));
  }
  const Eigen::Vector4d tau_a = s.G.partialPivLu().solve(v);
  out->tau_c.setZero();
  for (int i = 0; i < 4; ++i) out->tau_c(kBaselineActuated[i]) = tau_a(i);
  out->saturated = allocator_.Allocate(out->tau_c, &out->u);
  out->tau = allocator_.Wrench(out->u);
  out->nu_c.setZero();
  out->nu_c_dot.setZero();
  if (out->saturated) return;  // conditional integration (anti-windup)
  const bool lateral = (in.nu.head<3>() + in.nu.tail<3>().cross(params_.tracking_point)).x() >
                       params_.min_lateral_speed;
  integral_(0) += dt * s.e.x();
  integral_(1) += dt * s.e.z();
  integral_(2) += dt * in.eta(3);
  if (lateral) integral_(3) += dt * s.e.y();
}

}  // namespace handy
