// Open-loop thruster forces: constant forces, or steps (t_i, forces) each held from
// t_i until the next step, so that a vehicle model can be checked against trials or another
// simulator. No feedback: the state and the reference are ignored.
#pragma once

#include <string_view>
#include <vector>

#include "handy/actuation/thrusters.h"
#include "handy/control/controller.h"

namespace handy {

/// Forces [N] (one per thruster) applied from time t [s] on.
struct ThrustStep {
  double t = 0.0;
  ThrustVector forces;
};

class OpenLoopController final : public Controller {
 public:
  /// Constant forces from t = 0. Throws ConfigError("forces", ...) when the count differs
  /// from the thrusters', a force is not finite, or it lies outside a thruster's limits
  /// (key "forces[k]", the message names the thruster).
  OpenLoopController(const std::vector<Thruster>& thrusters, const ThrustVector& forces);
  /// Steps with strictly increasing t_i >= 0 (keys "steps[i].t", "steps[i].forces[k]"). Before
  /// the first step the forces are zero.
  OpenLoopController(const std::vector<Thruster>& thrusters, std::vector<ThrustStep> steps);

  std::string_view name() const noexcept override { return "open_loop"; }
  void Reset() noexcept override {}
  /// u = the forces of the last step with t_i <= t; tau = B u. No allocation, no exception.
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  const std::vector<ThrustStep>& steps() const noexcept { return steps_; }
  const ConfigMatrix& B() const noexcept { return B_; }

 private:
  void Validate(const std::vector<Thruster>& thrusters) const;

  ConfigMatrix B_;
  std::vector<ThrustStep> steps_;
  bool constant_ = false;  ///< built from constant forces (error keys say forces)
};

}  // namespace handy
