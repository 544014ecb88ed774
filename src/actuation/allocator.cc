#include "handy/actuation/allocator.h"

namespace handy {

ThrustAllocator::ThrustAllocator(const std::vector<Thruster>& thrusters)
    : B_(ConfigurationMatrix(thrusters)),
      B_pinv_(PseudoInverse(B_)),
      B_pinv_T_(B_pinv_.transpose()) {
  const auto n = static_cast<Eigen::Index>(thrusters.size());
  min_.resize(n);
  max_.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    min_(k) = thrusters[static_cast<size_t>(k)].min_force;
    max_(k) = thrusters[static_cast<size_t>(k)].max_force;
    has_limits_ = has_limits_ || thrusters[static_cast<size_t>(k)].limited();
  }
}

bool ThrustAllocator::Allocate(const Vector6& tau, ThrustVector* u) const noexcept {
  const Eigen::Index n = B_.cols();
  u->resize(n);  // within the fixed capacity: no allocation
  for (Eigen::Index k = 0; k < n; ++k) (*u)(k) = B_pinv_T_.col(k).dot(tau);  // paper eq. (11)
  if (!has_limits_) return false;
  bool any_saturated = false;
  // Saturated thrusters are held at their limit; the rest share what they cannot give.
  Eigen::Matrix<bool, Eigen::Dynamic, 1, 0, kMaxThrusters, 1> fixed(n);
  fixed.setConstant(false);
  for (Eigen::Index pass = 0; pass <= n; ++pass) {
    bool violated = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (fixed(k)) continue;
      if ((*u)(k) > max_(k) || (*u)(k) < min_(k)) {
        (*u)(k) = (*u)(k) > max_(k) ? max_(k) : min_(k);
        fixed(k) = true;
        violated = true;
      }
    }
    if (!violated) break;
    any_saturated = true;
    // Residual wrench for the free thrusters, solved with the saturated columns zeroed.
    ConfigMatrix B_free = B_;
    Vector6 residual = tau;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (fixed(k)) {
        residual -= B_.col(k) * (*u)(k);
        B_free.col(k).setZero();
      }
    }
    const ThrustVector u_free = PseudoInverse(B_free) * residual;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!fixed(k)) (*u)(k) = u_free(k);
    }
  }
  // Final guarantee: every force within its limits.
  for (Eigen::Index k = 0; k < n; ++k) {
    if ((*u)(k) > max_(k)) (*u)(k) = max_(k);
    if ((*u)(k) < min_(k)) (*u)(k) = min_(k);
  }
  return any_saturated;
}

}  // namespace handy
