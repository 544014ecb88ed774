// The sliding-mode baseline of paper section 5.2, "in the spirit of Elmokadem et al. (2016)": a
// MIMO sliding-mode controller on four surfaces at the tracking point E (baselines.md section
// 2.3; the exact surfaces of Elmokadem et al. are not reproduced there, see its section 2.1).
//
// Errors of E in the reference's heading frame, e~ = Rz(psi_d)ᵀ (p_E - p_E,d), e_psi =
// ssa(psi - psi_d), roll phi (reference 0). Surfaces, with integral terms:
//   sigma_x   = e_x_dot + 2 lambda_x e_x + lambda_x^2 ∫e_x                      (surge of E)
//   sigma_z   = e_z_dot + 2 lambda_z e_z + lambda_z^2 ∫e_z                      (heave of E)
//   sigma_phi = phi_dot + 2 lambda_phi phi + lambda_phi^2 ∫phi                  (roll)
//   sigma_psi = e_psi_dot + c_psi e_psi + c_v e_y_dot + c_y f(e_y) + c_I ∫e_y    (yaw + lateral)
// with f(e) = e_max tanh(e/e_max): the lateral error of E (which contains the unactuated sway)
// enters the yaw surface, so sway is compensated through yaw (Healey & Lienard 1993 idea).
// Each sigma_dot is affine in nu_dot (baselines.md section 0), so sigma_dot = F + G tau_a with
// G = Lambda M⁻¹ E_a (4 x 4, E_a = the actuated columns e_1, e_3, e_4, e_6) and F = sigma_dot at
// tau_a = 0 from the full model nu_dot = M⁻¹(E_a tau_a - C(nu) nu - D(nu) nu - g(eta)), including
// p_E,d_ddot, r_d_dot and the R_dot, T_dot terms (the section's full F, not the fallback):
//   tau_a = G⁻¹ (-F - K sat(Phi⁻¹ sigma)),   u = B⁺ E_a tau_a.
// The yaw surface's gains come from a triple pole at -omega (section 2.3, lever arm included).
// The current is unknown to the controller; the integral terms absorb it. Integrals advance by
// forward Euler and freeze while a thruster saturates.
#pragma once

#include <memory>

#include "handy/actuation/allocator.h"
#include "handy/common/field.h"
#include "handy/control/controller.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// Defaults: the project's task (U = 0.25 m/s, R_turn = 1.5 m); derivation in docs/baselines.md.
struct SmcParams {
  Vector3 tracking_point = Vector3(0.2, 0.0, 0.2);  ///< [m] E in the body frame (Table 1)
  double surge_lambda = 0.5;   ///< [1/s] lambda_x (double pole of the surge surface)
  double heave_lambda = 0.5;   ///< [1/s] lambda_z
  double roll_lambda = 1.0;    ///< [1/s] lambda_phi
  double yaw_pole = 1.0;       ///< [rad/s] omega = U/Delta, triple pole of the yaw/lateral surface
  double design_speed = 0.25;  ///< [m/s] U used in the yaw-surface pole placement
  /// [rad/m] c_v, the weight of the lateral velocity of E in the yaw surface; 0 (`auto` in
  /// the files): omega/U.
  double yaw_cv = 0.0;
  double lateral_saturation = 0.5;  ///< [m] e_max of f(e_y) = e_max tanh(e_y/e_max)
  /// [m/s] the lateral terms act only while the surge of E exceeds this (start ramps).
  double min_lateral_speed = 0.075;
  /// Reaching gains k_i [m/s^2, m/s^2, rad/s^2, rad/s^2] (surge, heave, roll, yaw).
  Eigen::Vector4d reaching_gain = Eigen::Vector4d(0.04, 0.04, 0.15, 0.25);
  /// Boundary layers phi_i [m/s, m/s, rad/s, rad/s] (surge, heave, roll, yaw).
  Eigen::Vector4d boundary_layer = Eigen::Vector4d(0.02, 0.02, 0.075, 0.1);

  /// The fields (common/field.h): the scenario's `controller:` map for kind smc.
  template <class Archive>
  void Serialize(Archive* a) {
    static constexpr std::array<std::string_view, 4> kChannels = {"surge", "heave", "roll", "yaw"};
    a->Visit("tracking_point", &tracking_point, Finite("m"));
    a->Visit("surge_lambda", &surge_lambda, Positive("1/s"));
    a->Visit("heave_lambda", &heave_lambda, Positive("1/s"));
    a->Visit("roll_lambda", &roll_lambda, Positive("1/s"));
    a->Visit("yaw_pole", &yaw_pole, Positive("rad/s"));
    a->Visit("design_speed", &design_speed, Positive("m/s"));
    a->Visit("yaw_cv", &yaw_cv, NonNegative("rad/m").OrWord("auto"));
    a->Visit("lateral_saturation", &lateral_saturation, Positive("m"));
    a->Visit("min_lateral_speed", &min_lateral_speed, NonNegative("m/s"));
    a->Visit("reaching_gain", &reaching_gain,
             Components<4>{kChannels, {"m/s^2", "m/s^2", "rad/s^2", "rad/s^2"}, Sign::kPositive});
    a->Visit("boundary_layer", &boundary_layer,
             Components<4>{kChannels, {"m/s", "m/s", "rad/s", "rad/s"}, Sign::kPositive});
  }
};

/// The yaw surface's coefficients (baselines.md section 2.3, pole placement with the lever arm).
struct SmcYawSurface {
  double c_psi = 0.0;  ///< [1/s]
  double c_v = 0.0;    ///< [rad/m]
  double c_y = 0.0;    ///< [rad/(m s)]
  double c_I = 0.0;    ///< [rad/(m s^2)]
};

/// Places the three closed-loop poles of the linearised yaw/lateral surface dynamics,
/// a s^3 + (c_psi + c_v U + c_y x_E) s^2 + (c_y U + c_I x_E) s + c_I U with a = 1 + c_v x_E,
/// at -omega: c_I = a omega^3/U, c_y = (3 a omega^2 - c_I x_E)/U, c_psi = 3 a omega - c_v U -
/// c_y x_E. Throws ConfigError when c_psi would not be positive or a <= 0.
SmcYawSurface YawSurfaceByPolePlacement(double omega, double U, double x_E, double c_v);

/// Throws ConfigError keyed by the field ("boundary_layer.roll") on out-of-range parameters.
void ValidateSmcParams(const SmcParams& p);

/// The four surfaces and their time derivative's parts at one instant (for tests).
struct SmcSurfaces {
  Eigen::Vector4d sigma = Eigen::Vector4d::Zero();  ///< [sigma_x, sigma_z, sigma_phi, sigma_psi]
  Eigen::Vector4d F = Eigen::Vector4d::Zero();      ///< sigma_dot at tau_a = 0
  Eigen::Matrix4d G = Eigen::Matrix4d::Zero();      ///< d sigma_dot / d tau_a
  Vector3 e = Vector3::Zero();                      ///< [m] e~ = Rz(psi_d)ᵀ (p_E - p_E,d)
  double e_psi = 0.0;                               ///< [rad] ssa(psi - psi_d)
};

class SlidingModeController final : public Controller {
 public:
  /// Throws ConfigError when the vehicle does not actuate surge, heave, roll and yaw.
  SlidingModeController(std::shared_ptr<const VehicleModel> model, const SmcParams& p);

  std::string_view name() const noexcept override { return "smc"; }
  Vector3 tracking_point() const noexcept override { return params_.tracking_point; }
  /// Its surfaces use J2 and its derivative (the attitude rates of E).
  bool uses_euler_rates() const noexcept override { return true; }
  void Reset() noexcept override { integral_.setZero(); }
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  /// Surfaces, F and G for a state, reference and integral state (pure; allocation-free).
  void Surfaces(const ControlInput& in, const Eigen::Vector4d& integral,
                SmcSurfaces* out) const noexcept;

  const SmcParams& params() const noexcept { return params_; }
  const SmcYawSurface& yaw_surface() const noexcept { return yaw_; }
  /// [∫e_x, ∫e_z, ∫phi, ∫e_y]
  const Eigen::Vector4d& integral_state() const noexcept { return integral_; }

 private:
  std::shared_ptr<const VehicleModel> model_;
  SmcParams params_;
  SmcYawSurface yaw_;
  ThrustAllocator allocator_;
  Eigen::Matrix<double, 6, 4> Minv_Ea_;  ///< M⁻¹ E_a, constant
  Eigen::Vector4d integral_ = Eigen::Vector4d::Zero();
};

}  // namespace handy
