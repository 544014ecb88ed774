// The paper's controller: the feedback-linearising inner loop of eq. (12) under the PI
// kinematic outer loop at E of eqs. (14)-(15) with the Handy matrix H of eq. (21).
//   tau_c = M (nu_c_dot + K (nu_c - nu)) + C(nu) nu + D(nu) nu + g(eta)     (12)
//   u     = B⁺ tau_c                                                         (11)
// The inner loop may instead be a sliding-mode or super-twisting law on the same nu_c and
// nu_c_dot (control/inner_loop.h, paper section 3.1). The integral state chi advances by
// forward Euler, chi += dt e, and is frozen while a thruster saturates (anti-windup by
// conditional integration), as are the inner loop's states.
#pragma once

#include <memory>
#include <string>

#include "handy/actuation/allocator.h"
#include "handy/common/field.h"
#include "handy/control/controller.h"
#include "handy/control/inner_loop.h"
#include "handy/guidance/kinematic_guidance.h"
#include "handy/model/vehicle_model.h"

namespace handy {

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
  /// The velocity loop on nu_c, nu_c_dot: eq. (12) (default) or a robust law (inner_loop.h).
  InnerLoop inner_loop = InnerLoop::kFeedbackLinearizing;
  SlidingModeParams sliding_mode;      ///< used when inner_loop is kSlidingMode
  SuperTwistingParams super_twisting;  ///< used when inner_loop is kSuperTwisting
  /// Bounded compensation (kinematic_guidance.h); inactive by default.
  CompensationBound bounded;

  /// The fields (common/field.h) of the scenario's `controller:` map for kind handy; the
  /// freed rotations are its `solution` key, which the io layer reads (it may be `auto`).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("task", &task, kDofList);
    a->Visit("tracking_point", &tracking_point, Finite("m"));
    a->Visit("K", &K, Positive("1/s").OneForAll());
    a->Visit("Kp", &Kp, Positive("1/s").OneForAll());
    a->Visit("Ki", &Ki, NonNegative("1/s^2").OneForAll());
    a->Visit("exact_H", &exact_H);
    a->Visit("inner_loop", &inner_loop, kInnerLoopNames);
    a->Visit("sliding_mode", &sliding_mode);
    a->Visit("super_twisting", &super_twisting);
    a->Visit("bounded", &bounded);
  }
};

/// h_OB, h_E and H for the parameters (checks the design rules; throws ConfigError).
struct HandySolution {
  DofMask h_OB, h_E;
  Matrix6 H;
};
HandySolution ResolveHandySolution(const VehicleModel& model, const HandyControllerParams& p);

/// What the control law gives at t_k before allocation (Step's first half).
struct HandyLawOutput {
  GuidanceOutput guidance;          ///< e, xi, nu_c, nu_c_dot of eqs. (14)-(21)
  Vector6 s = Vector6::Zero();      ///< velocity error nu - nu_c
  Vector6 tau_c = Vector6::Zero();  ///< the inner loop's wrench
};

class HandyController final : public Controller {
 public:
  HandyController(std::shared_ptr<const VehicleModel> model, const HandyControllerParams& p);

  std::string_view name() const noexcept override { return "handy"; }
  Vector3 tracking_point() const noexcept override { return guidance_.E(); }
  /// Eqs. (14)-(15) and (21) use J(eta_E) and its inverse: J2 is singular at pitch ±90 deg.
  bool uses_euler_rates() const noexcept override { return true; }
  void Reset() noexcept override {
    chi_.setZero();
    inner_.Reset();
  }
  /// Law(), allocation, then Advance() unless a thruster saturated.
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  /// The control law at t_k on the sampled state, with the states at t_k (no allocation).
  void Law(const ControlInput& in, const EulerTrig& c, HandyLawOutput* out) const noexcept;
  /// The states t_k -> t_k + dt for what Law() gave: chi += dt e, the inner loop's states.
  void Advance(const HandyLawOutput& law, double dt) noexcept;

  const KinematicGuidance& guidance() const noexcept { return guidance_; }
  const HandySolution& solution() const noexcept { return solution_; }
  const Vector6& integral_state() const noexcept { return chi_; }
  void set_integral_state(const Vector6& chi) noexcept { chi_ = chi; }
  const ThrustAllocator& allocator() const noexcept { return allocator_; }
  const InnerLoopLaw& inner_loop() const noexcept { return inner_; }
  InnerLoopLaw& inner_loop() noexcept { return inner_; }
  const HandyControllerParams& params() const noexcept { return params_; }
  const VehicleModel& model() const noexcept { return *model_; }

 private:
  std::shared_ptr<const VehicleModel> model_;
  HandyControllerParams params_;
  HandySolution solution_;
  KinematicGuidance guidance_;
  ThrustAllocator allocator_;
  InnerLoopLaw inner_;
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
