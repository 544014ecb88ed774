#include "handy/control/open_loop_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "handy/common/error.h"

namespace handy {

OpenLoopController::OpenLoopController(const std::vector<Thruster>& thrusters,
                                       const ThrustVector& forces)
    : B_(ConfigurationMatrix(thrusters)), steps_{ThrustStep{0.0, forces}}, constant_(true) {
  Validate(thrusters);
}

OpenLoopController::OpenLoopController(const std::vector<Thruster>& thrusters,
                                       std::vector<ThrustStep> steps)
    : B_(ConfigurationMatrix(thrusters)), steps_(std::move(steps)) {
  Validate(thrusters);
}

void OpenLoopController::Validate(const std::vector<Thruster>& thrusters) const {
  const bool constant = constant_;
  if (steps_.empty()) throw ConfigError("steps", "expected at least one step");
  for (size_t i = 0; i < steps_.size(); ++i) {
    const std::string key = constant ? std::string("forces") : fmt::format("steps[{}]", i);
    const ThrustStep& s = steps_[i];
    if (!std::isfinite(s.t) || s.t < 0.0) {
      throw ConfigError(key + ".t", fmt::format("expected a finite time >= 0 [s], got {}", s.t));
    }
    if (i > 0 && !(s.t > steps_[i - 1].t)) {
      throw ConfigError(
          key + ".t",
          fmt::format("step times must increase strictly: {} s after {} s", s.t, steps_[i - 1].t));
    }
    const std::string fkey = constant ? key : key + ".forces";
    if (s.forces.size() != static_cast<Eigen::Index>(thrusters.size())) {
      throw ConfigError(fkey, fmt::format("expected {} forces (one per thruster), got {}",
                                          thrusters.size(), s.forces.size()));
    }
    for (size_t k = 0; k < thrusters.size(); ++k) {
      const double f = s.forces(static_cast<Eigen::Index>(k));
      const Thruster& th = thrusters[k];
      const std::string where = fmt::format("{}[{}]", fkey, k);
      if (!std::isfinite(f)) {
        throw ConfigError(
            where, fmt::format("expected a finite force [N] (thruster {}), got {}", th.name, f));
      }
      if (!(f >= th.min_force && f <= th.max_force)) {  // finite-first
        throw ConfigError(where, fmt::format("{} N is outside the thruster's limits [{}, {}] N "
                                             "(thruster {})",
                                             f, th.min_force, th.max_force, th.name));
      }
    }
  }
}

void OpenLoopController::Step(const ControlInput& in, double /*dt*/, ControlOutput* out) noexcept {
  // Last step with t_i <= t (binary search over the sorted step times; no allocation).
  const auto it = std::upper_bound(steps_.begin(), steps_.end(), in.t,
                                   [](double t, const ThrustStep& s) { return t < s.t; });
  if (it == steps_.begin()) {
    out->u.setZero(B_.cols());
  } else {
    out->u = std::prev(it)->forces;
  }
  out->tau = B_ * out->u;
  out->tau_c = out->tau;
  out->nu_c.setZero();
  out->nu_c_dot.setZero();
  out->saturated = false;
}

}  // namespace handy
