#include "handy/sim/plant.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/sim/plant_step.h"

namespace handy {

Plant::Plant(const VehicleModel& model, std::vector<ThrusterFault> faults, double h, bool own_model,
             PlantAttitude attitude)
    : model_(model),
      faults_(std::move(faults)),
      h_(h),
      dynamics_(model.params().thrusters, h),
      own_model_(own_model),
      attitude_(attitude) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    const ThrusterFault& f = faults_[i];
    const std::string key = "faults[" + std::to_string(i) + "]";
    if (f.thruster < 0 || f.thruster >= model_.num_thrusters()) {
      throw ConfigError(key + ".thruster", "expected a thruster index in [0, " +
                                               std::to_string(model_.num_thrusters()) + "), got " +
                                               std::to_string(f.thruster));
    }
    if (!(f.at >= 0.0) || !std::isfinite(f.at)) {
      throw ConfigError(key + ".at",
                        "expected a finite time >= 0 [s], got " + fmt::format("{}", f.at));
    }
    if (!std::isfinite(f.force)) throw ConfigError(key + ".force", "expected a finite force [N]");
  }
  forces_differ_ = dynamics_.active() || !faults_.empty();
  F_.setZero(model_.num_thrusters());
}

void Plant::Reset(const Vector6& eta0, const Vector6& nu0) noexcept {
  x_.head<6>() = eta0;
  x_.tail<6>() = nu0;
  q_ = QuaternionFromEuler(eta0.tail<3>());
  started_ = false;
}

void Plant::StepQuaternion(const Vector6& tau_start, const Vector6& tau_mid, const Vector6& tau_end,
                           const Vector3& current_ned) noexcept {
  Vector13 xq;
  xq << x_.head<3>(), q_, x_.tail<6>();
  xq = PlantRk4StepQuaternion(model_, xq, tau_start, tau_mid, tau_end, current_ned, h_);
  q_ = xq.segment<4>(3);
  const Vector3 euler = EulerFromRotation(RotationFromQuaternion(q_));
  x_.head<3>() = xq.head<3>();
  x_.tail<6>() = xq.tail<6>();
  // Roll and yaw continuous, as the Euler plant's (the log's yaw is unwrapped): each new angle is
  // the previous one plus the smallest turn to it. Pitch is in [-90, 90] deg; passing through
  // ±90 deg, roll and yaw turn by 180 deg at once (the same attitude in Euler angles).
  x_(3) += Ssa(euler.x() - x_(3));
  x_(4) = euler.y();
  x_(5) += Ssa(euler.z() - x_(5));
}

void Plant::ApplyFaults(double t, ThrustVector* F) const noexcept {
  // Active from the instant `at` on, tolerant to the rounding of t_k = k h.
  for (const ThrusterFault& f : faults_) {
    if (t >= f.at - 1e-9 * h_) (*F)(f.thruster) = f.force;
  }
}

ThrustVector Plant::Forces(const ThrustVector& u, double t) const noexcept {
  if (!forces_differ_) return u;
  ThrustVector F = F_, F_start, F_mid, F_end;
  if (!started_) {
    for (int k = 0; k < static_cast<int>(F.size()); ++k) F(k) = dynamics_.Target(k, u(k));
  }
  dynamics_.Step(F, u, &F_start, &F_mid, &F_end);
  ApplyFaults(t, &F_start);
  return F_start;
}

void Plant::StepForces(const EulerTrig& c, const ThrustVector& u, double t,
                       const Vector3& current_ned, ThrustVector* F_t) noexcept {
  if (!forces_differ_) {  // the commanded forces, held over the step
    *F_t = u;
    const Vector6 tau = Wrench(u);
    if (attitude_ == PlantAttitude::kQuaternion) return StepQuaternion(tau, tau, tau, current_ned);
    x_ = PlantRk4Step(model_, x_, c, tau, current_ned, h_);
    return;
  }
  if (!started_) {  // the run starts with the thrusters at their first command's target
    for (int k = 0; k < static_cast<int>(F_.size()); ++k) F_(k) = dynamics_.Target(k, u(k));
    started_ = true;
  }
  ThrustVector F_mid, F_end;
  dynamics_.Step(F_, u, F_t, &F_mid, &F_end);
  if (!faults_.empty()) {
    ApplyFaults(t, F_t);
    ApplyFaults(t + 0.5 * h_, &F_mid);
    ApplyFaults(t + h_, &F_end);
  }
  F_ = F_end;
  // tau = B F (eq. 9) at the start, the middle and the end, in one pass over B's columns (each
  // sum in Wrench's order: the same bits as three calls).
  Vector6 tau_start = Vector6::Zero(), tau_mid = Vector6::Zero(), tau_end = Vector6::Zero();
  const ConfigMatrix& B = model_.B();
  for (Eigen::Index k = 0; k < F_end.size(); ++k) {
    tau_start += B.col(k) * (*F_t)(k);
    tau_mid += B.col(k) * F_mid(k);
    tau_end += B.col(k) * F_end(k);
  }
  if (attitude_ == PlantAttitude::kQuaternion) {
    return StepQuaternion(tau_start, tau_mid, tau_end, current_ned);
  }
  x_ = PlantRk4Step(model_, x_, c, tau_start, tau_mid, tau_end, current_ned, h_);
}

}  // namespace handy
