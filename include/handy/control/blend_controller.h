// Blending between two Handy solutions mid-mission (paper section 6: "switching, during the
// mission, between the different solutions to modify the behavior of the vehicle locally and
// notably its attitude"). Two complete Handy controllers, the first (a = 1, e.g. H_p: roll
// compensates sway) and the second (a = 0, e.g. H_r: yaw compensates sway), each with its own
// h_E and its own integral state, run on the same sampled state; the applied wrench is
//   tau_c = a tau_c(first) + (1 - a) tau_c(second),   then u = B⁺ tau_c (eq. 11).
// The weight a comes from a policy:
//   constant  a fixed (the reference law of the figures in docs/blending.md; a = 1 is the first
//   controller bit for bit, a = 0
//             the second);
//   balance   a state feedback that keeps the two compensating excursions apart in time
//             and within their bounds, with q_1, q_2 the excursions of the first and the
//             second's freed rotation (ssa(eta_i - eta_d,i): roll and yaw error for H_p and
//             H_r), x_i = q_i / b_i relative to the bounds b_1, b_2, q2_dot their rate (the
//             body rate about the axis minus the reference's), v the body velocity along the
//             task translation the vehicle lacks (sway), T = 1 while the reference turns:
//               z = c_0 + c_T T - k_1 |x_1| + k_2 |x_2| + k_3 x_2 q2_dot + k_4 x_1 x_2 - k_5 x_1 v
//               a_target = 1 / (1 + exp(-z))
//             (even in every signed quantity, so a turn to port and one to starboard are
//             treated alike). Read: a leans to the first solution (yaw held) by default and
//             in turns (c_0, c_T), moves to the second as the first's excursion grows (k_1),
//             back as the second's grows or grows fast (k_2, k_3) or when the two excursions
//             take the same sign, i.e. leave their compensating phase (k_4), and to the
//             second while the body sways in the direction its roll tilts it (k_5, which
//             damps the hull's lateral oscillation that the first solution leaves nearly
//             undamped). The gains were found by minimising max(peak roll / 10 deg, peak yaw
//             error / 5 deg) on the paper task (docs/blending.md).
// Bumpless transfer: a follows its target at a bounded rate |a_dot| <= weight_rate, so the
// applied wrench changes by at most weight_rate dt |tau_c(first) - tau_c(second)| a step on
// top of the controllers' own change; and with integration `weighted` each controller's
// integral advances by its share of the step (chi += a dt e, chi' += (1 - a) dt e'), so that
// the controller not in use does not wind up while the other one acts. `independent` (the
// reference law) integrates both fully. Both integrals freeze while a thruster saturates.
// Step is noexcept and allocation-free.
#pragma once

#include <memory>

#include "handy/actuation/allocator.h"
#include "handy/common/field.h"
#include "handy/control/controller.h"
#include "handy/control/handy_controller.h"

namespace handy {

enum class BlendPolicy { kConstant, kBalance };
enum class BlendIntegration { kIndependent, kWeighted };
/// The names of BlendIntegration in the files (`controller.blend.integration`).
inline constexpr std::array<Choice<BlendIntegration>, 2> kBlendIntegrationNames = {{
    {BlendIntegration::kWeighted, "weighted"},
    {BlendIntegration::kIndependent, "independent"},
}};

struct BlendParams {
  /// The rotations the two solutions free (first: a = 1, second: a = 0).
  DofMask first = (DofMask() << 0, 0, 0, 1, 0, 0).finished();   ///< default roll (H_p)
  DofMask second = (DofMask() << 0, 0, 0, 0, 0, 1).finished();  ///< default yaw (H_r)
  BlendPolicy policy = BlendPolicy::kConstant;
  double weight = 0.5;  ///< a of the constant policy, and a(0) of the others [-], in [0, 1]
  BlendIntegration integration = BlendIntegration::kWeighted;
  /// [1/s] bound on |a_dot| (bumpless transfer); infinite: a jumps to its target.
  double weight_rate = 0.555;
  // policy balance (defaults: tuned on the paper task, docs/blending.md):
  double bound_first = 0.17453292519943295;    ///< [rad] b_1 (10 deg)
  double bound_second = 0.087266462599716474;  ///< [rad] b_2 (5 deg)
  double bias = 6.704;                         ///< c_0 [-]
  double turn_bias = 1.102;                    ///< c_T [-]
  double first_gain = 6.982;                   ///< k_1 [-]
  double second_gain = 3.658;                  ///< k_2 [-]
  double second_rate_gain = 18.24;             ///< k_3 [s/rad]
  double cross_gain = 1.941;                   ///< k_4 [-]
  double sway_gain = 85.74;                    ///< k_5 [s/m]

  /// The fields of `controller.blend` (common/field.h) but `policy` (the io layer's
  /// blend.policy also says off) and `first` (the scenario's controller.solution).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("second", &second, kDofList);
    a->Visit("weight", &weight, NonNegative("-"));
    a->Visit("integration", &integration, kBlendIntegrationNames);
    a->Visit("weight_rate", &weight_rate, Positive("1/s").AllowInfinite());
    a->Visit("bound_first_deg", &bound_first, Degrees(Sign::kPositive));
    a->Visit("bound_second_deg", &bound_second, Degrees(Sign::kPositive));
    a->Visit("bias", &bias, Finite("-"));
    a->Visit("turn_bias", &turn_bias, Finite("-"));
    a->Visit("first_gain", &first_gain, Finite("-"));
    a->Visit("second_gain", &second_gain, Finite("-"));
    a->Visit("second_rate_gain", &second_rate_gain, Finite("s/rad"));
    a->Visit("cross_gain", &cross_gain, Finite("-"));
    a->Visit("sway_gain", &sway_gain, Finite("s/m"));
  }
};

/// The fields of `p` (its Serialize), weight in [0, 1] and `second` one rotation; throws
/// ConfigError ("blend.<key>") otherwise. What needs the first solution too is checked by
/// BlendController ("solution", "blend.second").
void ValidateBlendParams(const BlendParams& p);

class BlendController final : public Controller {
 public:
  /// `base` gives E, the task, the gains and the inner loop of both controllers (its
  /// freed_rotations are replaced by p.first and p.second). Throws ConfigError.
  BlendController(std::shared_ptr<const VehicleModel> model, const HandyControllerParams& base,
                  const BlendParams& p);

  std::string_view name() const noexcept override { return "blend"; }
  Vector3 tracking_point() const noexcept override { return first_.tracking_point(); }
  bool uses_euler_rates() const noexcept override { return true; }  // as HandyController
  void Reset() noexcept override;
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  /// The weight a applied at the last step (a(0) before the first).
  double weight() const noexcept { return a_; }
  const HandyController& first() const noexcept { return first_; }
  const HandyController& second() const noexcept { return second_; }
  const BlendParams& params() const noexcept { return params_; }
  /// The policy's target for a at this input (before the rate bound).
  double TargetWeight(const ControlInput& in) const noexcept;

 private:
  static HandyControllerParams With(HandyControllerParams p, const DofMask& freed) {
    p.freed_rotations = freed;
    return p;
  }

  BlendParams params_;
  HandyController first_, second_;
  ThrustAllocator allocator_;
  int first_dof_ = 3, second_dof_ = 5;  // the compensating rotations (for the balance policy)
  int lacking_dof_ = 1;                 // the task translation no thruster gives (sway)
  double a_ = 0.5;
  bool started_ = false;  // a(0) is the policy's first target (no jump at the start)
};

}  // namespace handy
