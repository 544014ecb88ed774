#include "handy/control/los_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"

namespace handy {

Eigen::Matrix4d ActuatedInverseInertia(const VehicleModel& model, const char* controller_name) {
  const DofMask h = ActuatedDofs(model.B());
  for (int k : kBaselineActuated) {
    if (h(k) == 0.0) {
      throw ConfigError("thrusters",
                        fmt::format("the {} baseline needs thrusters that actuate surge, heave, "
                                    "roll and yaw independently; this vehicle actuates {}",
                                    controller_name, DofListString(h)),
                        ConfigSubject::kVehicle);
    }
  }
  Eigen::Matrix4d A;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) A(i, j) = model.M_inv()(kBaselineActuated[i], kBaselineActuated[j]);
  }
  return A;
}

void ValidateLosParams(const LosParams& p) {
  ValidateFields(p);
  ValidateLosGuidanceParams(p.guidance);  // its cross-field conditions
}

LosController::LosController(std::shared_ptr<const VehicleModel> model,
                             std::shared_ptr<const Path> path, const LosParams& p)
    : model_(std::move(model)), params_(p) {
  ValidateLosParams(params_);
  const Eigen::Matrix4d A = ActuatedInverseInertia(*model_, "LOS");
  W_ = A.inverse();  // M⁻¹ is positive definite, so its principal 4 x 4 block is invertible
  for (int i = 0; i < 4; ++i) SMinv_.row(i) = model_->M_inv().row(kBaselineActuated[i]);
  guidance_ = LosGuidance(std::move(path), params_.tracking_point, params_.guidance);
  allocator_ = ThrustAllocator(model_->params().thrusters);
  Reset();
}

void LosController::Reset() noexcept {
  gstate_ = LosGuidanceState{};
  surge_int_ = heave_int_ = 0.0;
  last_ = LosGuidanceOutput{};
}

void LosController::Step(const ControlInput& in, double dt, ControlOutput* out) noexcept {
  const LosParams& P = params_;
  guidance_.Evaluate(in.ref, in.eta, in.nu, gstate_, &last_);
  const LosGuidanceOutput& g = last_;
  const EulerTrig c = in.Trig();
  const Matrix3 R = RotationBodyToNed(c);
  const Vector3& E = P.tracking_point;
  const Vector3 w = in.nu.tail<3>();
  const Vector3 v_E = in.nu.head<3>() + w.cross(E);  // velocity of E in the body frame

  // Desired body velocities from the guidance (baselines.md sections 1.2, 1.3).
  const double u_E_d = std::sqrt(std::max(g.speed_d * g.speed_d - v_E.y() * v_E.y(), 0.0));
  const double u_d = u_E_d - w.cross(E).x();
  const double w_E_d = (g.z_dot_d - R(2, 0) * v_E.x() - R(2, 1) * v_E.y()) / R(2, 2);
  const double w_d = w_E_d - w.cross(E).z();

  // Desired accelerations of the actuated DOFs (section 1.6).
  const double e_u = u_d - in.nu(0), e_w = w_d - in.nu(2);
  Eigen::Vector4d a;
  a(0) = P.surge_bandwidth * e_u + P.surge_integral * surge_int_;
  a(1) = P.heave_bandwidth * e_w + P.heave_integral * heave_int_;
  a(2) = -P.roll_bandwidth * P.roll_bandwidth * in.eta(3) -
         2.0 * P.roll_damping * P.roll_bandwidth * in.nu(3);
  a(3) = 2.0 * P.yaw_damping * P.yaw_bandwidth * (g.r_d - in.nu(5)) +
         P.yaw_bandwidth * P.yaw_bandwidth * Ssa(g.psi_d - in.eta(5));

  // Feedback linearisation of the actuated rows: S nu_dot = S M⁻¹ (E_a tau_a - n) = a.
  const Vector6 n = model_->Coriolis(in.nu) + model_->Damping(in.nu) + model_->Restoring(c);
  const Eigen::Vector4d tau_a = W_ * (a + SMinv_ * n);
  out->tau_c.setZero();
  for (int i = 0; i < 4; ++i) out->tau_c(kBaselineActuated[i]) = tau_a(i);
  out->saturated = allocator_.Allocate(out->tau_c, &out->u);
  out->tau = allocator_.Wrench(out->u);
  out->nu_c.setZero();
  out->nu_c(0) = u_d;
  out->nu_c(2) = w_d;
  out->nu_c(5) = g.r_d;
  out->nu_c_dot.setZero();

  if (out->saturated) return;  // conditional integration (anti-windup, baselines.md section 4)
  surge_int_ += dt * e_u;
  heave_int_ += dt * e_w;
  gstate_.y_int += dt * g.state_dot.y_int;
  gstate_.z_int += dt * g.state_dot.z_int;
  const double bound = P.guidance.alos_bound;
  gstate_.beta_hat = std::clamp(gstate_.beta_hat + dt * g.state_dot.beta_hat, -bound, bound);
}

}  // namespace handy
