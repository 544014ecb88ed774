// The kinematic outer loop of paper section 3.1 with the Handy matrix of section 4:
//   xi      = eta_d_dot + Kp e + Ki chi,            e = eta_d - eta_E, chi_dot = e   (14b)
//   nu~_E   = J(eta)⁻¹ xi                                                            (14b)
//   nu_c    = H T⁻¹ diag(h_E) nu~_E                                                  (21)
//   nu_c_dot= H T⁻¹ diag(h_E) (d(J⁻¹)/dt xi + J⁻¹ xi_dot), exact time derivative
// Masking by h_E (docs/conventions.md section 2): the components of e, chi and xi with
// h_E = 0 are zero in the earth frame, and those of nu~_E in the body frame; with the mask,
// H T⁻¹ diag(h_E) nu~_E equals eqs. (19)-(20). Angle errors are wrapped with ssa.
#pragma once

#include "handy/common/types.h"
#include "handy/kinematics/kinematics.h"
#include "handy/trajectory/trajectory.h"

namespace handy {

struct GuidanceOutput {
  Vector6 e = Vector6::Zero();           ///< masked error eta_d - eta_E (angles wrapped)
  Vector6 xi = Vector6::Zero();          ///< masked PI velocity at E, earth frame
  Vector6 nu_tilde_E = Vector6::Zero();  ///< J⁻¹ xi (before the body mask)
  Vector6 nu_c = Vector6::Zero();
  Vector6 nu_c_dot = Vector6::Zero();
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

 private:
  Vector3 E_ = Vector3::Zero();
  Matrix6 H_ = Matrix6::Identity();
  DofMask h_E_ = DofMask::Ones();
  Vector6 Kp_ = Vector6::Zero(), Ki_ = Vector6::Zero();
  Matrix6 P_ = Matrix6::Identity();
};

/// Error of the tracking point against the reference, e = eta_d - eta_E, angles wrapped with
/// ssa, not masked (what the logs and metrics report).
Vector6 TrackingError(const Reference& ref, const Vector6& eta, const Vector3& E) noexcept;
Vector6 TrackingError(const Reference& ref, const Vector6& eta, const EulerTrig& c,
                      const Vector3& E) noexcept;

}  // namespace handy
