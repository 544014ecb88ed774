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

}  // namespace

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
