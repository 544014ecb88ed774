// The velocity (inner) loop under the kinematic guidance: what turns nu_c and nu_c_dot of
// eq. (21) into the wrench tau_c. All three laws share the model-based part of eq. (12) and
// differ in the correction a(s) of the velocity error s = nu - nu_c:
//   tau_c = M (nu_c_dot + a(s)) + C(nu) nu + D(nu) nu + g(eta)
//   feedback_linearizing  a = -K s                                          (paper eq. 12)
//   sliding_mode          a = -k sat(s / Phi)                 (Yoerger and Slotine 1985)
//   super_twisting        a = -alpha |s|^(1/2) sign(s) + w,  w_dot = -(beta/2) sign(s)
//                         alpha_dot = omega sign(|s| - mu) (alpha >= alpha_m),
//                         beta = 2 epsilon alpha + lambda + 4 epsilon^2
//                         (adaptive super-twisting, Shtessel, Moreno, Plestan, Fridman and
//                         Poznyak 2010; the real-sliding band mu of Shtessel, Taleb and
//                         Plestan 2012)
// per DOF, component by component. s = 0 is the sliding surface: with the outer loop (14b)
// it is e_dot + Kp e + Ki chi = 0 at E, the integral surface of Yoerger and Slotine's design,
// so that the velocity loop is the place where a sliding mode belongs (paper section 3.1).
//
// The robust corrections act on the actuated DOFs only (h_OB): on the others no thruster can
// drive s to zero, and a switching term or an integral would only push wrench into the
// actuated rows through the off-diagonal terms of M (and wind up). There the correction
// stays eq. (12)'s -K s, so that the three laws differ only where they can act.
//
// With an exact model the closed loop per actuated DOF is s_dot = a(s) (+ delta, the matched
// model error or disturbance as an acceleration):
//   sliding mode: |s| falls at a rate of at least k - |delta| outside the boundary layer
//     |s| <= Phi and stays in it once there when |delta| < k (Slotine and Li 1991, section
//     7.2); inside, s_dot = -(k/Phi) s + delta. Sampled with a zero-order hold of dt, the
//     layer stays invariant when dt k / Phi <= 1 (the builder checks it).
//   super-twisting: s and s_dot reach zero in finite time when |delta_dot| is bounded and
//     the gains are large enough (Moreno and Osorio 2012 give the time from a quadratic
//     Lyapunov function); sampled with dt, |s| = O(dt^2) (Levant 1993).
// The states (w, alpha) advance by forward Euler after the control is computed, like the
// outer loop's integral, and are frozen while a thruster saturates.
#pragma once

#include <array>
#include <string_view>

#include "handy/common/field.h"
#include "handy/common/types.h"
#include "handy/kinematics/kinematics.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// Which law closes the velocity loop (`controller.inner_loop`).
enum class InnerLoop { kFeedbackLinearizing, kSlidingMode, kSuperTwisting };

/// The names the scenario files use.
inline constexpr std::array<Choice<InnerLoop>, 3> kInnerLoopNames = {{
    {InnerLoop::kFeedbackLinearizing, "feedback_linearizing"},
    {InnerLoop::kSlidingMode, "sliding_mode"},
    {InnerLoop::kSuperTwisting, "super_twisting"},
}};

/// Yoerger and Slotine (1985) style sliding mode with a boundary layer (`controller.sliding_mode`).
/// Units per DOF: translations in m, rotations in rad.
struct SlidingModeParams {
  /// k: the switching gain [m/s^2 | rad/s^2], the largest correction, which bounds the
  /// matched model error the law rejects. Default: tuned on the paper task (about twice the
  /// largest correction eq. (12) applies there; yaw kept under eq. (12)'s response to the
  /// yaw-rate jump at a junction, so that the peak thrust stays under eq. (12)'s).
  Vector6 gain = (Vector6() << 0.1, 0.1, 0.1, 3.0, 0.1, 1.0).finished();
  /// Phi: the boundary layer [m/s | rad/s]; inside, the law is linear with slope k/Phi [1/s].
  /// Default: k/16, twice eq. (12)'s K = 8 inside the layer.
  Vector6 boundary_layer = (Vector6() << 0.1, 0.1, 0.1, 3.0, 0.1, 1.0).finished() / 16.0;

  /// `controller.sliding_mode` (common/field.h); each value one number for all DOFs or six.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("gain", &gain, Positive("m/s^2 | rad/s^2").OneForAll());
    a->Visit("boundary_layer", &boundary_layer, Positive("m/s | rad/s").OneForAll());
  }
};

/// Adaptive super-twisting (`controller.super_twisting`). Units per DOF with L = m for
/// translations and rad for rotations: alpha in L^(1/2)/s^(3/2), beta and lambda in L/s^3.
struct SuperTwistingParams {
  /// alpha(0), the initial gain. Default: tuned on the paper task like the sliding mode's gain.
  Vector6 alpha = (Vector6() << 0.3, 0.3, 0.3, 3.0, 0.3, 2.0).finished();
  /// alpha_m, the lowest gain adaptation reaches. Default: alpha(0).
  Vector6 alpha_min = (Vector6() << 0.3, 0.3, 0.3, 3.0, 0.3, 2.0).finished();
  /// omega = omega_1 sqrt(gamma_1 / 2) [L^(1/2)/s^(5/2)]: the rate of adaptation; 0 keeps
  /// alpha = alpha(0) (the fixed-gain super-twisting of Levant 1993). Default: alpha(0)/2 per s.
  Vector6 alpha_rate = (Vector6() << 0.15, 0.15, 0.15, 1.5, 0.15, 1.0).finished();
  /// mu [L/s]: alpha grows while |s| > mu, falls while |s| < mu (above the O(dt^2) band).
  Vector6 band = (Vector6() << 0.002, 0.002, 0.002, 0.01, 0.01, 0.01).finished();
  /// epsilon [L^(1/2)/s^(3/2)] in beta. Default: alpha(0)/4, so that beta = 0.75 alpha^2,
  /// near Levant's (1993) ratio beta = 1.1 L for alpha = 1.5 sqrt(L).
  Vector6 epsilon = (Vector6() << 0.075, 0.075, 0.075, 0.75, 0.075, 0.5).finished();
  Vector6 lambda = Vector6::Zero();  ///< lambda [L/s^3] in beta

  /// `controller.super_twisting` (common/field.h); alpha >= alpha_min is checked by
  /// ValidateSuperTwisting.
  template <class Archive>
  void Serialize(Archive* a) {
    constexpr std::string_view kGain = "m^(1/2)/s^(3/2) | rad^(1/2)/s^(3/2)";
    a->Visit("alpha", &alpha, Positive(kGain).OneForAll());
    a->Visit("alpha_min", &alpha_min, Positive(kGain).OneForAll());
    a->Visit("alpha_rate", &alpha_rate,
             NonNegative("m^(1/2)/s^(5/2) | rad^(1/2)/s^(5/2)").OneForAll());
    a->Visit("band", &band, Positive("m/s | rad/s").OneForAll());
    a->Visit("epsilon", &epsilon, Positive(kGain).OneForAll());
    a->Visit("lambda", &lambda, NonNegative("m/s^3 | rad/s^3").OneForAll());
  }
};

/// The fields of `p` and alpha >= alpha_min in every DOF; throws ConfigError
/// ("super_twisting.alpha[i]") otherwise. Checked whatever the inner loop, as a file's
/// section is read whole.
void ValidateSuperTwisting(const SuperTwistingParams& p);

/// The states of the inner loop that evolve (super-twisting only; zero otherwise).
struct InnerLoopState {
  Vector6 w = Vector6::Zero();      ///< super-twisting integral term [L/s^2]
  Vector6 alpha = Vector6::Zero();  ///< super-twisting gain
};

/// The correction a(s) of the header and its state. Built once; Correction and Advance are
/// noexcept and allocation-free.
class InnerLoopLaw {
 public:
  InnerLoopLaw() = default;
  /// K is eq. (12)'s gain; h_OB the actuated DOFs. Throws ConfigError ("sliding_mode.gain[i]",
  /// "super_twisting.<key>[i]") on gains or layers that are not finite and > 0 (>= 0 for
  /// alpha_rate, lambda) in the law chosen.
  InnerLoopLaw(InnerLoop kind, const Vector6& K, const DofMask& h_OB,
               const SlidingModeParams& sliding_mode, const SuperTwistingParams& super_twisting);

  InnerLoop kind() const noexcept { return kind_; }
  /// a(s) with s = nu - nu_c, from the current state.
  Vector6 Correction(const Vector6& s) const noexcept;
  /// State t_k -> t_k + dt (forward Euler) for the s the correction was computed with.
  void Advance(const Vector6& s, double dt) noexcept;
  void Reset() noexcept;

  const InnerLoopState& state() const noexcept { return state_; }
  void set_state(const InnerLoopState& x) noexcept { state_ = x; }
  /// beta = 2 epsilon alpha + lambda + 4 epsilon^2 for the current alpha.
  Vector6 Beta() const noexcept;

 private:
  InnerLoop kind_ = InnerLoop::kFeedbackLinearizing;
  Vector6 K_ = Vector6::Zero();
  DofMask robust_ = DofMask::Zero();  // h_OB: where the robust correction acts
  SlidingModeParams sm_;
  SuperTwistingParams st_;
  InnerLoopState state_;
};

/// Throws ConfigError ("sliding_mode.gain[i]") when a sliding mode's slope inside
/// the boundary layer, k/Phi, exceeds 1/dt: the sampled law would then overshoot the layer
/// and chatter instead of staying in it (the header's invariance condition).
void CheckInnerLoopSampling(InnerLoop kind, const SlidingModeParams& sliding_mode, double dt);

/// tau_c = M (nu_c_dot + a) + C(nu) nu + D(nu) nu + g(eta): eq. (12) with the correction a.
Vector6 InnerLoopWrench(const VehicleModel& model, const EulerTrig& c, const Vector6& nu,
                        const Vector6& nu_c_dot, const Vector6& a) noexcept;

}  // namespace handy
