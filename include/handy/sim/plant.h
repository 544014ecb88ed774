// The plant: the vehicle the simulation moves, apart from the model the controller uses. It
// owns the state x = [eta; nu], the thrusters' response to their commands
// (actuation/thruster_dynamics.h) and their failures, known to the plant only. Over a step the
// commands are held (zero-order hold); the forces follow their closed-form response, evaluated at
// the RK4 stages' instants, and the state advances by RK4 on paper eq. (7) with the wrench
// tau = B F of the plant's thrusters (eq. 9). The attitude is integrated as Euler angles (eq. 2,
// singular at pitch ±90 deg) or, with PlantAttitude::kQuaternion, as a unit quaternion (no
// singularity; the Euler angles are derived from it after each step, roll and yaw continuous).
// Step is noexcept and allocation-free.
#pragma once

#include <vector>

#include "handy/actuation/thruster_dynamics.h"
#include "handy/model/vehicle_model.h"
#include "handy/sim/plant_step.h"

namespace handy {

/// A failed thruster: stuck at `force` from time `at` on (force 0: a dead thruster).
struct ThrusterFault {
  int thruster = 0;    ///< index in the plant's thrusters
  double at = 0.0;     ///< [s]
  double force = 0.0;  ///< [N]
};

/// How the plant integrates its attitude.
enum class PlantAttitude { kEuler, kQuaternion };

class Plant {
 public:
  /// `own_model`: the plant's vehicle is not the controller's, so its wrench is always B F of
  /// its own thrusters; otherwise, while the forces equal the commands, the controller's wrench
  /// (B u of the same thrusters, the same numbers) is applied as it is. h [s] is the step.
  /// Throws ConfigError: thruster dynamics out of range (thrusters[k].time_constant, ...), or a
  /// fault with a thruster index out of range (faults[i].thruster), a time not finite or < 0
  /// (faults[i].at), a force not finite (faults[i].force).
  Plant(const VehicleModel& model, std::vector<ThrusterFault> faults, double h,
        bool own_model = true, PlantAttitude attitude = PlantAttitude::kEuler);

  const VehicleModel& model() const noexcept { return model_; }
  const std::vector<ThrusterFault>& faults() const noexcept { return faults_; }
  /// The thrusters' forces differ from their commands (a response or a fault): the wrench is
  /// then the plant's B F at each stage instead of one wrench held over the step.
  bool forces_differ() const noexcept { return forces_differ_; }

  /// x = [eta0; nu0]; the thrusters start at their first command's target (the run starts in
  /// motion, its thrusters running).
  void Reset(const Vector6& eta0, const Vector6& nu0) noexcept;
  /// [eta; nu], the Euler angles the quaternion plant's attitude is seen through included.
  const Vector12& state() const noexcept { return x_; }
  PlantAttitude attitude() const noexcept { return attitude_; }
  /// The quaternion plant's attitude [eta, eps1, eps2, eps3] (unit); the Euler plant's, derived.
  Vector4 quaternion() const noexcept {
    return attitude_ == PlantAttitude::kQuaternion ? q_ : QuaternionFromEuler(x_.segment<3>(3));
  }

  /// Advances the state over [t, t + h] with the commands u held (tau_u: the controller's
  /// wrench B u, used as said above). `c` is the trig of the state's Euler angles. Writes the
  /// forces at t into *F_t.
  void Step(const EulerTrig& c, const ThrustVector& u, const Vector6& tau_u, double t,
            const Vector3& current_ned, ThrustVector* F_t) noexcept {
    if (forces_differ_ || own_model_) return StepForces(c, u, t, current_ned, F_t);
    *F_t = u;  // the controller's wrench, held over the step, as the plant always did
    if (attitude_ == PlantAttitude::kQuaternion)
      return StepQuaternion(tau_u, tau_u, tau_u, current_ned);
    x_ = PlantRk4Step(model_, x_, c, tau_u, current_ned, h_);
  }

  /// The forces at t for the commands u, as the next Step would apply them at its start
  /// (for the last logged sample, whose commands are not applied).
  ThrustVector Forces(const ThrustVector& u, double t) const noexcept;

  /// tau = B F (eq. 9), column by column, as ThrustAllocator::Wrench.
  Vector6 Wrench(const ThrustVector& F) const noexcept {
    Vector6 tau = Vector6::Zero();
    for (Eigen::Index k = 0; k < F.size(); ++k) tau += model_.B().col(k) * F(k);
    return tau;
  }

 private:
  /// Step with the wrench of the plant's own thrusters.
  void StepForces(const EulerTrig& c, const ThrustVector& u, double t, const Vector3& current_ned,
                  ThrustVector* F_t) noexcept;
  /// The quaternion plant's RK4 step (PlantRk4StepQuaternion), then x_'s Euler angles from q_.
  void StepQuaternion(const Vector6& tau_start, const Vector6& tau_mid, const Vector6& tau_end,
                      const Vector3& current_ned) noexcept;
  /// Overrides the forces of the thrusters failed at time t.
  void ApplyFaults(double t, ThrustVector* F) const noexcept;

  const VehicleModel& model_;
  std::vector<ThrusterFault> faults_;
  double h_;
  ThrusterDynamics dynamics_;
  bool forces_differ_ = false;
  bool own_model_ = true;
  PlantAttitude attitude_ = PlantAttitude::kEuler;
  bool started_ = false;  // the thrusters' forces F_ hold a state
  Vector12 x_ = Vector12::Zero();
  Vector4 q_ = Vector4(1.0, 0.0, 0.0, 0.0);  // the quaternion plant's attitude
  ThrustVector F_;                           // the forces at the start of the next step
};

}  // namespace handy
