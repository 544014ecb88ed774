// One RK4 step of the plant x = [eta; nu] with the wrench held over the step (zero-order hold,
// docs/conventions.md section 4): the step the Simulator takes, usable on its own by a user's
// real-time loop or a hardware-in-the-loop plant. noexcept, no allocation.
#pragma once

#include "handy/kinematics/kinematics.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// x(t + h) by the classic RK4 (Fossen 2021, appendix B) for x_dot = model.StateDerivative(x,
/// tau, current). Equal to Rk4Step (sim/rk4.h) on that function up to rounding (tested), but
/// the stages' Euler-angle trig comes from `c` by angle addition (ShiftedEulerTrig), not
/// from three sincos calls per stage.
Vector12 PlantRk4Step(const VehicleModel& model, const Vector12& x, const EulerTrig& c,
                      const Vector6& tau, const Vector3& current_ned, double h) noexcept;
inline Vector12 PlantRk4Step(const VehicleModel& model, const Vector12& x, const Vector6& tau,
                             const Vector3& current_ned, double h) noexcept {
  return PlantRk4Step(model, x, EulerTrig(x.segment<3>(3)), tau, current_ned, h);
}

/// The same step for a wrench that varies over the step, given at the instants the stages
/// evaluate: tau_start at t (k1), tau_mid at t + h/2 (k2, k3), tau_end at t + h (k4). With the
/// three equal it is the step above, bit for bit.
Vector12 PlantRk4Step(const VehicleModel& model, const Vector12& x, const EulerTrig& c,
                      const Vector6& tau_start, const Vector6& tau_mid, const Vector6& tau_end,
                      const Vector3& current_ned, double h) noexcept;

/// The quaternion plant's step: x = [p (3, NED); q (4, unit, [eta, eps1, eps2, eps3]); nu (6)]
/// by the classic RK4 on p_dot = R(q) v, q_dot = T_q(q) omega (Fossen 2021 section 2.2.2) and
/// eq. (7) for nu, then q normalised. No Euler angles, so no singularity at theta = ±90 deg.
/// The wrenches as in the step above.
Vector13 PlantRk4StepQuaternion(const VehicleModel& model, const Vector13& x,
                                const Vector6& tau_start, const Vector6& tau_mid,
                                const Vector6& tau_end, const Vector3& current_ned,
                                double h) noexcept;

}  // namespace handy
