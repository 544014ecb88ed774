// The paper's controller: the feedback-linearising inner loop of eq. (12) under the PI
// kinematic outer loop at E of eqs. (14)-(15) with the Handy matrix H of eq. (21).
//   tau_c = M (nu_c_dot + K (nu_c - nu)) + C(nu) nu + D(nu) nu + g(eta)     (12)
//   u     = B⁺ tau_c                                                         (11)
// The integral state chi advances by forward Euler, chi += dt e, and is frozen while a
// thruster saturates (anti-windup by conditional integration).
#pragma once

#include <memory>
#include <string>

#include "handy/actuation/allocator.h"
#include "handy/control/controller.h"
#include "handy/guidance/kinematic_guidance.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// Which actuated rotation compensates the missing translation.
enum class Compensation { kNone, kRoll, kYaw, kPitch };

struct HandyControllerParams {
  Vector3 tracking_point = Vector3(0.2, 0.0, 0.2);  ///< [m] E in the body frame (Table 1)
  Vector6 K = Vector6::Constant(8.0);               ///< [1/s] inner-loop gain (Table 1)
  Vector6 Kp = Vector6::Constant(8.0);              ///< [1/s] (Table 1)
  Vector6 Ki = Vector6::Constant(2.0);              ///< [1/s^2] (Table 1)
  /// DOFs required at E by the task (paper section 2.1: surge, sway, heave, yaw).
  DofMask task = (DofMask() << 1, 1, 1, 0, 0, 1).finished();
  /// The compensating rotations freed (a mask); empty mask = no compensation (H = diag(h_OB),
  /// h_E = task ∪ actuated, the parallel-convergence case of Fig. 6).
  DofMask freed_rotations = DofMask::Zero();
  /// Use the exact H (solve the task rows of T) instead of Algorithm 1.
  bool exact_H = false;
};

/// h_OB, h_E and H for the parameters (checks the design rules; throws ConfigError).
struct HandySolution {
  DofMask h_OB, h_E;
  Matrix6 H;
};
HandySolution ResolveHandySolution(const VehicleModel& model, const HandyControllerParams& p);

class HandyController final : public Controller {
 public:
  HandyController(std::shared_ptr<const VehicleModel> model, const HandyControllerParams& p);

  std::string_view name() const noexcept override { return "handy"; }
  Vector3 tracking_point() const noexcept override { return guidance_.E(); }
  void Reset() noexcept override { chi_.setZero(); }
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  const KinematicGuidance& guidance() const noexcept { return guidance_; }
  const HandySolution& solution() const noexcept { return solution_; }
  const Vector6& integral_state() const noexcept { return chi_; }
  void set_integral_state(const Vector6& chi) noexcept { chi_ = chi; }
  const ThrustAllocator& allocator() const noexcept { return allocator_; }

 private:
  std::shared_ptr<const VehicleModel> model_;
  HandyControllerParams params_;
  HandySolution solution_;
  KinematicGuidance guidance_;
  ThrustAllocator allocator_;
  Vector6 chi_ = Vector6::Zero();
};

/// tau_c of eq. (12).
Vector6 FeedbackLinearizingWrench(const VehicleModel& model, const Vector6& eta, const Vector6& nu,
                                  const Vector6& nu_c, const Vector6& nu_c_dot,
                                  const Vector6& K) noexcept;
/// The same with the sines and cosines of eta's Euler angles already computed.
Vector6 FeedbackLinearizingWrench(const VehicleModel& model, const EulerTrig& c, const Vector6& nu,
                                  const Vector6& nu_c, const Vector6& nu_c_dot,
                                  const Vector6& K) noexcept;

}  // namespace handy
