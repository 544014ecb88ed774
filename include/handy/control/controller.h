// The controller interface shared by the Handy-matrix controller and the baselines.
//
// The simulator samples the state at t_k, calls Step once, holds the thruster forces over the
// step (zero-order hold), and integrates the plant. Step computes with the controller's state
// at t_k and then advances that state to t_k + dt by forward Euler (docs/conventions.md
// section 4). Step is noexcept and allocation-free.
#pragma once

#include <string_view>

#include "handy/common/types.h"
#include "handy/kinematics/kinematics.h"
#include "handy/trajectory/trajectory.h"

namespace handy {

struct ControlInput {
  double t = 0.0;
  Vector6 eta = Vector6::Zero();  ///< sampled pose of the body origin (NED, ZYX Euler)
  Vector6 nu = Vector6::Zero();   ///< sampled body velocity (w.r.t. the earth)
  Reference ref;                  ///< eta_d(t) and its derivatives
  /// Optional: the sines and cosines of eta's Euler angles, when the caller has them already
  /// (the simulator does; they must be those of `eta`). Null: the controller computes them.
  const EulerTrig* trig = nullptr;

  EulerTrig Trig() const noexcept { return trig ? *trig : EulerTrig(eta.tail<3>()); }
};

struct ControlOutput {
  ThrustVector u;                   ///< [N] thruster forces (n_thrusters)
  Vector6 tau = Vector6::Zero();    ///< B u, the wrench the thrusters produce
  Vector6 tau_c = Vector6::Zero();  ///< the wrench the control law asked for
  /// Velocity reference, when the controller has one (Handy: eq. 21; LOS: its commands
  /// [u_d, 0, w_d, 0, 0, r_d]); zero otherwise.
  Vector6 nu_c = Vector6::Zero();
  Vector6 nu_c_dot = Vector6::Zero();
  bool saturated = false;  ///< a thruster hit its limit this step
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string_view name() const noexcept = 0;
  /// Resets the internal state (integrators) to zero.
  virtual void Reset() noexcept = 0;
  /// Control at t_k from the sampled state, then internal state t_k -> t_k + dt.
  virtual void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept = 0;
  /// [m] The point of the body (body frame) whose pose the controller drives to the
  /// reference: E for the paper's controller and the baselines; the body origin by default.
  /// The simulator logs the errors of this point unless told otherwise.
  virtual Vector3 tracking_point() const noexcept { return Vector3::Zero(); }
  /// The control law uses J2 (paper eq. 2c) or its inverse, singular at pitch ±90 deg: with a
  /// quaternion plant the simulator then still stops a run there (the controller's singularity).
  virtual bool uses_euler_rates() const noexcept { return false; }
};

}  // namespace handy
