// The kinematic outer loop of paper section 3.1 with the Handy matrix of section 4:
//   xi      = eta_d_dot + Kp e + Ki chi,            e = eta_d - eta_E, chi_dot = e   (14b)
//   nu~_E   = J(eta)⁻¹ xi                                                            (14b)
//   nu_c    = H T⁻¹ diag(h_E) nu~_E                                                  (21)
//   nu_c_dot= H T⁻¹ diag(h_E) (d(J⁻¹)/dt xi + J⁻¹ xi_dot), exact time derivative
// Masking by h_E (docs/conventions.md section 2): the components of e, chi and xi with
// h_E = 0 are zero in the earth frame, and those of nu~_E in the body frame; with the mask,
// H T⁻¹ diag(h_E) nu~_E equals eqs. (19)-(20). Angle errors are wrapped with ssa.
#pragma once

#include "handy/common/field.h"
#include "handy/common/types.h"
#include "handy/kinematics/kinematics.h"
#include "handy/trajectory/trajectory.h"

namespace handy {

/// Bounded compensation (docs/configuration.md, `controller.bounded`): keeps each freed
/// (compensating) rotation's angle error q = ssa(eta_i - eta_d,i) within +-angle and the
/// translational correction at E within a speed, so that the demand stays within the
/// thrusters while E still converges.
///   correction: c = Kp e + Ki chi (translation, earth frame) becomes c min(1, v_max / |c|)
///     (a saturated PI; its exact time derivative goes into nu_c_dot);
///   angle: the control barrier function h = angle -+ q (Ames et al. 2017) asks
///     -gamma (angle + q) <= q_dot <= gamma (angle - q); with q_dot = [J2(eta)]_j omega -
///     eta_d_dot_i, the compensating body rate of nu_c (eq. 21) is clamped to the interval
///     this gives for it, the other body rates taken as measured (the min-norm change of nu_c
///     that keeps h >= 0, the closed form of the one-constraint CBF quadratic program). Where
///     the clamp acts, nu_c_dot takes the bound's derivative (-gamma q_dot + eta_d_ddot_i) /
///     J2_jj (the slower terms left out).
/// Both are off at 0 (today's guidance, bit for bit). GuidanceOutput::limited tells the
/// controller that one of them acts, and the integral state chi then freezes (conditional
/// integration), so that nothing winds up while the correction is held back.
struct CompensationBound {
  double angle = 0.0;             ///< [rad] bound on |q| of each freed rotation; 0: off
  double correction_speed = 0.0;  ///< [m/s] bound on |Kp e + Ki chi| (translation); 0: off
  double barrier_rate = 2.0;      ///< [1/s] gamma of the barrier
  bool active() const noexcept { return angle > 0.0 || correction_speed > 0.0; }

  /// `controller.bounded` (common/field.h); angle_deg below 90 is checked by HandyController.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("angle_deg", &angle, Degrees(Sign::kNonNegative));
    a->Visit("correction_speed", &correction_speed, NonNegative("m/s"));
    a->Visit("barrier_rate", &barrier_rate, Positive("1/s"));
  }
};

struct GuidanceOutput {
  Vector6 e = Vector6::Zero();           ///< masked error eta_d - eta_E (angles wrapped)
  Vector6 xi = Vector6::Zero();          ///< masked PI velocity at E, earth frame
  Vector6 nu_tilde_E = Vector6::Zero();  ///< J⁻¹ xi (before the body mask)
  Vector6 nu_c = Vector6::Zero();
  Vector6 nu_c_dot = Vector6::Zero();
  bool limited = false;  ///< a CompensationBound acted (the correction or a compensating rate)
};

class KinematicGuidance {
 public:
  KinematicGuidance() = default;
  /// E [m] in the body frame; H from Algorithm 1 (or diag(h_OB) for no compensation);
  /// Kp, Ki diagonal gains.
  KinematicGuidance(const Vector3& E, const Matrix6& H, const DofMask& h_E, const Vector6& Kp,
                    const Vector6& Ki);

  /// Pure function of (reference, state, integral state chi); noexcept, no allocation.
  void Evaluate(const Reference& ref, const Vector6& eta, const Vector6& nu, const Vector6& chi,
                GuidanceOutput* out) const noexcept {
    Evaluate(ref, eta, EulerTrig(eta.tail<3>()), nu, chi, out);
  }
  /// The same with the sines and cosines of eta's Euler angles already computed.
  void Evaluate(const Reference& ref, const Vector6& eta, const EulerTrig& c, const Vector6& nu,
                const Vector6& chi, GuidanceOutput* out) const noexcept;

  const Vector3& E() const noexcept { return E_; }
  const Matrix6& H() const noexcept { return H_; }
  const DofMask& h_E() const noexcept { return h_E_; }
  /// P = H T⁻¹ diag(h_E), constant.
  const Matrix6& P() const noexcept { return P_; }

  /// Bounds the compensation of the `freed` rotations (a mask over DOFs 4..6); see
  /// CompensationBound. Without a call (or with an inactive bound) nothing changes.
  void set_bound(const CompensationBound& bound, const DofMask& freed) noexcept {
    bound_ = bound;
    freed_ = freed;
  }
  const CompensationBound& bound() const noexcept { return bound_; }

 private:
  void ApplyBound(const Reference& ref, const Vector6& eta, const EulerTrig& c, const Vector6& nu,
                  GuidanceOutput* out) const noexcept;

  Vector3 E_ = Vector3::Zero();
  Matrix6 H_ = Matrix6::Identity();
  DofMask h_E_ = DofMask::Ones();
  Vector6 Kp_ = Vector6::Zero(), Ki_ = Vector6::Zero();
  Matrix6 P_ = Matrix6::Identity();
  CompensationBound bound_;
  DofMask freed_ = DofMask::Zero();
};

/// eta_d - eta_E with the angles wrapped (ssa), from the pose of E (TrackingPointPose).
Vector6 TrackingErrorOf(const Reference& ref, const Vector6& eta_E) noexcept;
/// Error of the tracking point against the reference, e = eta_d - eta_E, angles wrapped with
/// ssa, not masked (what the logs and metrics report).
Vector6 TrackingError(const Reference& ref, const Vector6& eta, const Vector3& E) noexcept;
Vector6 TrackingError(const Reference& ref, const Vector6& eta, const EulerTrig& c,
                      const Vector3& E) noexcept;

}  // namespace handy
