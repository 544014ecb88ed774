#include "handy/sim/plant_step.h"

namespace handy {
namespace {

// k_i = f(x + a_i h k_{i-1}); the stage angles are x's plus a_i h times the previous stage's
// angle rates, so their trig is c shifted by that increment.
inline Vector12 Rk4(const VehicleModel& model, const Vector12& x, const EulerTrig& c,
                    const Vector6& tau_start, const Vector6& tau_mid, const Vector6& tau_end,
                    const Vector3& current_ned, double h) noexcept {
  const Vector3 angles = x.segment<3>(3);
  const Vector12 k1 = model.StateDerivative(x, c, tau_start, current_ned);
  const Vector12 k2 = model.StateDerivative(
      x + (0.5 * h) * k1, ShiftedEulerTrig(c, angles, (0.5 * h) * k1.segment<3>(3)), tau_mid,
      current_ned);
  const Vector12 k3 = model.StateDerivative(
      x + (0.5 * h) * k2, ShiftedEulerTrig(c, angles, (0.5 * h) * k2.segment<3>(3)), tau_mid,
      current_ned);
  const Vector12 k4 = model.StateDerivative(
      x + h * k3, ShiftedEulerTrig(c, angles, h * k3.segment<3>(3)), tau_end, current_ned);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// x_dot of the quaternion state x = [p; q; nu]: p_dot = R(q) v, q_dot = T_q(q) omega
/// (Fossen 2021 section 2.2.2), nu_dot from eq. (7) with the attitude as R(q).
inline Vector13 QuaternionStateDerivative(const VehicleModel& model, const Vector13& x,
                                          const Vector6& tau, const Vector3& current_ned) noexcept {
  const Vector4 q = x.segment<4>(3);
  const Vector6 nu = x.tail<6>();
  const Matrix3 R = RotationFromQuaternion(q);
  Vector13 dx;
  dx.head<3>() = R * nu.head<3>();
  dx.segment<4>(3) = QuaternionRate(q, nu.tail<3>());
  dx.tail<6>() = model.AccelerationFromRotation(R, nu, tau, current_ned);
  return dx;
}

}  // namespace

Vector13 PlantRk4StepQuaternion(const VehicleModel& model, const Vector13& x,
                                const Vector6& tau_start, const Vector6& tau_mid,
                                const Vector6& tau_end, const Vector3& current_ned,
                                double h) noexcept {
  const Vector13 k1 = QuaternionStateDerivative(model, x, tau_start, current_ned);
  const Vector13 k2 = QuaternionStateDerivative(model, x + (0.5 * h) * k1, tau_mid, current_ned);
  const Vector13 k3 = QuaternionStateDerivative(model, x + (0.5 * h) * k2, tau_mid, current_ned);
  const Vector13 k4 = QuaternionStateDerivative(model, x + h * k3, tau_end, current_ned);
  Vector13 next = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  // RK4 keeps |q| = 1 only to O(h^5) a step: project back on the unit sphere (the stages
  // themselves use R(q) of a q a few 1e-12 off unit, a difference of the same order).
  next.segment<4>(3).normalize();
  return next;
}

Vector12 PlantRk4Step(const VehicleModel& model, const Vector12& x, const EulerTrig& c,
                      const Vector6& tau, const Vector3& current_ned, double h) noexcept {
  return Rk4(model, x, c, tau, tau, tau, current_ned, h);
}

Vector12 PlantRk4Step(const VehicleModel& model, const Vector12& x, const EulerTrig& c,
                      const Vector6& tau_start, const Vector6& tau_mid, const Vector6& tau_end,
                      const Vector3& current_ned, double h) noexcept {
  return Rk4(model, x, c, tau_start, tau_mid, tau_end, current_ned, h);
}

}  // namespace handy
