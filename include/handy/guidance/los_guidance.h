// Line-of-sight trajectory-tracking guidance for the tracking point E (baselines.md section 1;
// Breivik & Fossen 2005, 2009; MSS LOSchi.m, ILOSpsi.m, ALOSpsi.m).
//
// Every error is evaluated at p_E, the position of E, not at the body origin (baselines.md
// section 1.1, "for this vehicle"). Horizontal steering on the path's tangent at the projection
// of p_E, along-track speed so that E keeps pace with the moving target, and a vertical rate for
// the actuated heave:
//   chi_d = chi_p + atan(-e/Delta)                                  (1.1; LOSchi.m)
//   psi_d = chi_d - beta_E (measured crab of E, optional) - beta_hat (ALOS)
//   ILOS:  chi_r = -atan((e + kappa y_int)/Delta),
//          y_int_dot = Delta e / (Delta^2 + (e + kappa y_int)^2)     (1.4; ILOSpsi.m)
//   ALOS:  beta_hat_dot = gamma_h Delta e / sqrt(Delta^2 + e^2), |beta_hat| <= M  (1.4; ALOSpsi.m)
//   U_d   = (U_t - kappa_s s_t / sqrt(s_t^2 + Delta_s^2)) sqrt(e^2 + Delta^2)/Delta   (1.3)
//   z_dot_cmd = z_dot_t - U_t h' / sqrt(h'^2 + e^2 + Delta_v^2), h' = h + kappa_v z_int  (1.2)
//   r_d   = chi_p_dot + chi_r_dot - beta_hat_dot                     (1.5)
// with e the cross-track error (starboard positive), s_t = (station of p_p + along-track error)
// - sigma_t(t) the arc-length lead of E over the target, and h = z_E - z_t.
// The integral states advance by forward Euler in Advance(); Evaluate() is a pure function.
#pragma once

#include <memory>

#include "handy/common/field.h"
#include "handy/common/types.h"
#include "handy/trajectory/trajectory.h"

namespace handy {

/// Current/crab compensation of the LOS heading (baselines.md section 1.4).
enum class LosIntegral {
  kNone,      ///< plain lookahead LOS
  kIntegral,  ///< ILOS (Børhaug et al. 2008; MSS ILOSpsi.m)
  kAdaptive,  ///< ALOS (Fossen 2023; MSS ALOSpsi.m)
};
/// The names of LosIntegral in the files (`controller.integral`).
inline constexpr std::array<Choice<LosIntegral>, 3> kLosIntegralNames = {{
    {LosIntegral::kNone, "none"},
    {LosIntegral::kIntegral, "ilos"},
    {LosIntegral::kAdaptive, "alos"},
}};

/// Defaults: the project's task (U = 0.25 m/s, R_turn = 1.5 m), derived in docs/baselines.md.
struct LosGuidanceParams {
  double lookahead = 0.25;           ///< [m] Delta = R_turn/6, kept below the turn radius
  double vertical_lookahead = 0.75;  ///< [m] Delta_v of the vertical rate law (1.0 m x 1.5/2)
  double speed_gain = 0.075;         ///< [m/s] kappa_s, the largest speed correction (30 % of U)
  double speed_lookahead = 0.1;      ///< [m] Delta_s: along-track rate kappa_s/Delta_s = 0.75 1/s
  /// Subtract the measured crab angle of E, beta_E = atan2(v_E, u_E) from E's velocity over
  /// ground, so that the LOS angle commands E's course (Breivik & Fossen's course control;
  /// baselines.md section 1.1 "heading vs. course").
  bool measured_crab = true;
  LosIntegral integral = LosIntegral::kNone;
  double ilos_gain = 0.0625;  ///< [m/s] ILOS kappa = U/(4 zeta^2), zeta = 1
  double alos_gain = 1.0;     ///< [rad/(m s)] ALOS gamma_h = U/(4 zeta^2 Delta^2), zeta = 1
  double alos_bound = 0.349;  ///< [rad] projection bound M on beta_hat (20 deg, as MSS)
  /// [m/s] vertical integral gain kappa_v (ILOS form in the vertical), used when `integral` is not
  /// kNone.
  double vertical_integral_gain = 0.0625;
  double min_speed = 0.1;  ///< [m/s] lower bound on U_d (0.4 U)
  double max_speed = 0.4;  ///< [m/s] upper bound on U_d (1.6 U)

  /// The fields (common/field.h), keys of the scenario's `controller:` map for kind los.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("lookahead", &lookahead, Positive("m"));
    a->Visit("vertical_lookahead", &vertical_lookahead, Positive("m"));
    a->Visit("speed_gain", &speed_gain, NonNegative("m/s"));
    a->Visit("speed_lookahead", &speed_lookahead, Positive("m"));
    a->Visit("measured_crab", &measured_crab);
    a->Visit("integral", &integral, kLosIntegralNames);
    a->Visit("ilos_gain", &ilos_gain, NonNegative("m/s"));
    a->Visit("alos_gain", &alos_gain, NonNegative("rad/(m s)"));
    a->Visit("alos_bound", &alos_bound, Positive("rad"));
    a->Visit("vertical_integral_gain", &vertical_integral_gain, NonNegative("m/s"));
    a->Visit("min_speed", &min_speed, NonNegative("m/s"));
    a->Visit("max_speed", &max_speed, Positive("m/s"));
  }
};

/// Checks the fields (ValidateFields) and min_speed <= max_speed, alos_bound < pi/2; throws
/// ConfigError keyed by the field ("lookahead").
void ValidateLosGuidanceParams(const LosGuidanceParams& p);

/// The integral/adaptive states of the LOS guidance.
struct LosGuidanceState {
  double y_int = 0.0;     ///< [m s] ILOS cross-track integral (scaled as in ILOSpsi.m)
  double beta_hat = 0.0;  ///< [rad] ALOS crab estimate
  double z_int = 0.0;     ///< [m s] vertical integral
};

struct LosGuidanceOutput {
  PathProjection projection;      ///< projection of p_E onto the path
  double cross_track = 0.0;       ///< [m] e, positive when E is to starboard of the path
  double along_track_lead = 0.0;  ///< [m] s_t, positive when E is ahead of the target
  double vertical_error = 0.0;    ///< [m] h = z_E - z_t, positive when E is too deep
  double course_d = 0.0;          ///< [rad] chi_d (unwrapped like the path)
  double crab = 0.0;              ///< [rad] beta_E, the measured crab of E (0 if not used)
  double psi_d = 0.0;             ///< [rad] heading command
  double r_d = 0.0;               ///< [rad/s] heading-rate feed-forward
  double speed_d = 0.0;           ///< [m/s] U_d, the desired horizontal speed of E
  double z_dot_d = 0.0;           ///< [m/s] commanded down-rate of E
  LosGuidanceState state_dot;     ///< time derivatives of the integral states
};

class LosGuidance {
 public:
  LosGuidance() = default;
  /// `path` is the horizontal path the target moves on; E [m] in the body frame.
  LosGuidance(std::shared_ptr<const Path> path, const Vector3& E, const LosGuidanceParams& p);

  /// Pure function of the reference (the target), the sampled state and the integral states.
  /// noexcept, no allocation.
  void Evaluate(const Reference& ref, const Vector6& eta, const Vector6& nu,
                const LosGuidanceState& state, LosGuidanceOutput* out) const noexcept;

  const LosGuidanceParams& params() const noexcept { return params_; }
  const Path& path() const noexcept { return *path_; }

 private:
  std::shared_ptr<const Path> path_;
  Vector3 E_ = Vector3::Zero();
  LosGuidanceParams params_;
};

}  // namespace handy
