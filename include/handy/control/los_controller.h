// The LOS baseline of paper section 5.2 ("drawn from Breivik and Fossen, 2005"): the LOS
// guidance of los_guidance.h at the tracking point E, over a feedback-linearising velocity loop
// on the four actuated DOFs of the vehicle (surge, heave, roll, yaw) built from the same vehicle
// model (baselines.md section 1.6, second option):
//   a_u = k_u (u_d - u) + k_ui ∫(u_d - u)                       surge: E's speed along its course
//   a_w = k_w (w_d - w) + k_wi ∫(w_d - w)                       heave: E's down-rate
//   a_p = -omega_phi^2 phi - 2 zeta_phi omega_phi p             roll regulated to zero
//   a_r = 2 zeta_psi omega_psi (r_d - r) + omega_psi^2 ssa(psi_d - psi)   yaw: heading, with the
//         LOS rate r_d of section 1.5 as feed-forward (its own derivative is not fed forward)
//   tau_a = (S M⁻¹ E_a)⁻¹ (a + S M⁻¹ (C(nu) nu + D(nu) nu + g(eta))),  tau = E_a tau_a,  u = B⁺ tau
// where S selects the actuated rows and E_a = [e_1 e_3 e_4 e_6] injects the actuated wrench, so
// the actuated accelerations are exactly a in the model (sway and pitch stay passive). The
// desired body velocities follow from the guidance: u_d from U_d and the lateral velocity of E,
// w_d by inverting z_dot_E = row 3 of J1 (v + omega x E) for w (baselines.md section 1.2).
// The current is unknown to the controller (the model terms use nu over ground); the integral
// terms absorb it. Integrals advance by forward Euler and freeze while a thruster saturates.
// ControlOutput::nu_c carries the inner loop's velocity reference [u_d, 0, w_d, 0, 0, r_d]
// (for the logs; nu_c_dot is zero).
#pragma once

#include <memory>

#include "handy/actuation/allocator.h"
#include "handy/control/controller.h"
#include "handy/guidance/los_guidance.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// Defaults: the project's task (U = 0.25 m/s, R_turn = 1.5 m); derivation in docs/baselines.md.
struct LosParams {
  Vector3 tracking_point = Vector3(0.2, 0.0, 0.2);  ///< [m] E in the body frame (Table 1)
  LosGuidanceParams guidance;    ///< outer loop (lookahead, speed law, ILOS/ALOS)
  double surge_bandwidth = 1.0;  ///< [rad/s] k_u
  double surge_integral = 0.1;   ///< [1/s^2] k_ui = k_u^2/10 (MSS pole placement, 1.6)
  double heave_bandwidth = 1.0;  ///< [rad/s] k_w
  double heave_integral = 0.1;   ///< [1/s^2] k_wi = k_w^2/10
  double roll_bandwidth = 1.5;   ///< [rad/s] omega_phi
  double roll_damping = 1.0;     ///< [-] zeta_phi
  double yaw_bandwidth = 2.0;    ///< [rad/s] omega_psi (>= 2 U/Delta; 3 exceeds H_r's thrust)
  double yaw_damping = 1.0;      ///< [-] zeta_psi

  /// The fields (common/field.h): the scenario's `controller:` map for kind los, the
  /// guidance's keys at the same level.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("tracking_point", &tracking_point, Finite("m"));
    guidance.Serialize(a);
    a->Visit("surge_bandwidth", &surge_bandwidth, Positive("rad/s"));
    a->Visit("surge_integral", &surge_integral, NonNegative("1/s^2"));
    a->Visit("heave_bandwidth", &heave_bandwidth, Positive("rad/s"));
    a->Visit("heave_integral", &heave_integral, NonNegative("1/s^2"));
    a->Visit("roll_bandwidth", &roll_bandwidth, Positive("rad/s"));
    a->Visit("roll_damping", &roll_damping, Positive("-"));
    a->Visit("yaw_bandwidth", &yaw_bandwidth, Positive("rad/s"));
    a->Visit("yaw_damping", &yaw_damping, Positive("-"));
  }
};

/// Throws ConfigError keyed by the field ("yaw_damping") on out-of-range parameters.
void ValidateLosParams(const LosParams& p);

class LosController final : public Controller {
 public:
  /// `path`: the path the reference moves on (the LOS needs its geometry, not only eta_d(t)).
  /// Throws ConfigError when the vehicle does not actuate surge, heave, roll and yaw.
  LosController(std::shared_ptr<const VehicleModel> model, std::shared_ptr<const Path> path,
                const LosParams& p);

  std::string_view name() const noexcept override { return "los"; }
  Vector3 tracking_point() const noexcept override { return params_.tracking_point; }
  void Reset() noexcept override;
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  const LosParams& params() const noexcept { return params_; }
  const LosGuidance& guidance() const noexcept { return guidance_; }
  /// The guidance output of the last Step (for logs and tests).
  const LosGuidanceOutput& last_guidance() const noexcept { return last_; }
  const LosGuidanceState& guidance_state() const noexcept { return gstate_; }

 private:
  std::shared_ptr<const VehicleModel> model_;
  LosParams params_;
  LosGuidance guidance_;
  ThrustAllocator allocator_;
  Eigen::Matrix4d W_;                  ///< (S M⁻¹ E_a)⁻¹, constant
  Eigen::Matrix<double, 4, 6> SMinv_;  ///< S M⁻¹
  LosGuidanceState gstate_;
  double surge_int_ = 0.0, heave_int_ = 0.0;  ///< [m] integrals of the velocity errors
  LosGuidanceOutput last_;
};

/// Indices of surge, heave, roll and yaw in nu: the DOFs the baselines actuate.
inline constexpr int kBaselineActuated[4] = {0, 2, 3, 5};

/// Checks that the vehicle's thrusters actuate surge, heave, roll and yaw independently
/// (throws ConfigError "vehicle.thrusters" otherwise), and returns S M⁻¹ E_a (4 x 4).
Eigen::Matrix4d ActuatedInverseInertia(const VehicleModel& model, const char* controller_name);

}  // namespace handy
