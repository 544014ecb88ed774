// Reconfiguration after a thruster failure (docs/reconfiguration.md): the paper's controller,
// told that thrusters failed, switches to a Handy controller for the actuation that remains.
//
// At setup, for each failure (in the order of their times) the controller builds the vehicle
// without the failed thrusters (their columns of B, eq. 9-10, removed), enumerates the
// solutions of the remaining thrusters for the task (guidance/solutions.h, paper section 4.3)
// and builds one HandyController per candidate, best first: every valid solution of the task as
// EnumerateSolutions ranks them (fewest task DOFs given up, then Algorithm 1 exact), or, when
// the task has none, every reduced task as RankedReducedTasks ranks them. The best candidate is
// switched in at the failure's time plus the detection delay (the first control instant at or
// after it); everything the step needs exists beforehand, so the switch allocates nothing.
//
// The stuck force of a failed thruster is a known disturbance: the wrench b_k F_k of eq. (9) is
// subtracted from the control law's tau_c before the remaining thrusters are allocated,
// u_r = B_r⁺ (tau_c - b_k F_k) (eq. 11 on the reduced B), and the failed thruster's command is
// its stuck force (so that ControlOutput::tau = B u is the wrench the thrusters produce). The
// detector that isolates a stuck thruster reads where it stuck; a dead thruster is F_k = 0.
//
// Bumpless: at the switch the new controller's commands u_r(t_s) differ from the ones the
// thrusters were running (the old allocation, a different H); the difference
// delta = u_applied(t_s-) - u_r(t_s) is added to the commands and decays as
// exp(-(t - t_s) / transition), so the applied wrench is continuous at the switch and its change
// per step is the ordinary one plus |delta| (1 - exp(-dt / transition)). transition = 0 switches
// hard. The integral state chi of eq. (14b), the integral of e = eta_d - eta_E at the same E in
// the earth frame, is the same quantity for a DOF controlled at E before and after: it is
// carried for those DOFs and zeroed for the others (integral: carry), or zeroed (reset). It keeps
// the conditional integration of HandyController (frozen while a thruster saturates), so nothing
// winds up against the remaining thrusters' limits; between the failure and its detection the
// old controller integrates at most detection_delay times its error.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "handy/common/field.h"
#include "handy/control/controller.h"
#include "handy/control/handy_controller.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// What the controller is told of a failed thruster: stuck at `force` from time `at` on.
struct ThrusterFailure {
  int thruster = 0;    ///< index in the controller's vehicle's thrusters
  double at = 0.0;     ///< [s]
  double force = 0.0;  ///< [N]; 0: a dead thruster
};

enum class ReconfigurationPolicy { kOff, kBest };
inline constexpr std::array<Choice<ReconfigurationPolicy>, 2> kReconfigurationPolicyNames = {{
    {ReconfigurationPolicy::kOff, "off"},
    {ReconfigurationPolicy::kBest, "best"},
}};

/// What happens to the integral state chi at a switch (see the header).
enum class IntegralTransfer { kCarry, kReset };
inline constexpr std::array<Choice<IntegralTransfer>, 2> kIntegralTransferNames = {{
    {IntegralTransfer::kCarry, "carry"},
    {IntegralTransfer::kReset, "reset"},
}};

/// `controller.reconfiguration` (docs/configuration.md); off by default (today's controller).
struct ReconfigurationParams {
  /// off: the controller is not told of failures; best: it switches to the best candidate.
  ReconfigurationPolicy policy = ReconfigurationPolicy::kOff;
  double detection_delay = 0.0;  ///< [s] from a failure to the controller being told of it
  double transition = 1.0;       ///< [s] decay time of the bumpless command offset; 0: hard switch
  IntegralTransfer integral = IntegralTransfer::kCarry;
  bool active() const noexcept { return policy != ReconfigurationPolicy::kOff; }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("policy", &policy, kReconfigurationPolicyNames);
    a->Visit("detection_delay", &detection_delay, NonNegative("s"));
    a->Visit("transition", &transition, NonNegative("s"));
    a->Visit("integral", &integral, kIntegralTransferNames);
  }
};

/// A configuration the controller can run: the DOFs it controls at E and how.
struct ControllerConfiguration {
  DofMask task = DofMask::Zero();   ///< the DOFs required at E
  DofMask freed = DofMask::Zero();  ///< the compensating rotations
  bool exact_H = false;
  /// "surge, sway, heave, yaw by roll", "surge, sway by yaw", "surge, yaw (no compensation)".
  std::string Describe() const;
};

/// One switch, planned at setup; `t` is set when it happens.
struct Reconfiguration {
  std::vector<int> failed;  ///< the thrusters failed so far (indices, this failure's last)
  double fault_at = 0.0;    ///< [s] the failure's time
  double planned_at = 0.0;  ///< [s] fault_at + detection_delay
  double t = std::numeric_limits<double>::quiet_NaN();  ///< [s] when it happened; NaN: not yet
  ControllerConfiguration from, to;
  /// The candidates for the remaining thrusters, best first (`to` is the first).
  std::vector<ControllerConfiguration> candidates;
  /// Whether `to` is a reduced task (the task had no solution without the failed thrusters).
  bool reduced = false;
  std::string reason;  ///< what failed, when it was told, what remains possible, what was picked
};

class ReconfiguringController final : public Controller {
 public:
  /// `params` as for HandyController (its freed_rotations: the solution before any failure);
  /// `failures` in any order (failures[i] is the scenario's faults[i]). Throws ConfigError:
  /// "reconfiguration.policy" (off, or no failure to be told of), "faults[i].thruster" (out of
  /// range, or failing twice), "faults[i]" (no candidate left for the remaining thrusters).
  /// The candidates that break a design rule are left out (the reason says so).
  ReconfiguringController(std::shared_ptr<const VehicleModel> model,
                          const HandyControllerParams& params,
                          std::vector<ThrusterFailure> failures,
                          const ReconfigurationParams& reconfiguration);

  std::string_view name() const noexcept override { return "handy"; }
  Vector3 tracking_point() const noexcept override { return nominal_.tracking_point(); }
  bool uses_euler_rates() const noexcept override { return true; }  // Handy controllers
  /// Back to the controller as built (before any failure), its states zero.
  void Reset() noexcept override;
  /// At the first instant t >= a switch's planned time the switch happens; then the active
  /// controller's law, allocation on the remaining thrusters (the stuck wrench subtracted), the
  /// decaying bumpless offset, and its Advance unless a thruster saturated.
  void Step(const ControlInput& in, double dt, ControlOutput* out) noexcept override;

  /// The switches planned (in time order) and, for those made, when.
  const std::vector<Reconfiguration>& reconfigurations() const noexcept { return plan_; }
  /// The number of switches made (0: the controller as built).
  int stage() const noexcept { return active_; }
  /// The controller running now (the nominal one at stage 0).
  const HandyController& active() const noexcept;
  const HandyController& nominal() const noexcept { return nominal_; }
  const ReconfigurationParams& params() const noexcept { return params_; }

 private:
  struct Stage {
    std::vector<int> kept;  // remaining thrusters (indices of the full vehicle)
    ThrustVector stuck_u;   // full size: the stuck forces at the failed thrusters, else 0
    Vector6 stuck_wrench;   // B stuck_u
    std::shared_ptr<const VehicleModel> model;  // the vehicle without the failed thrusters
    std::vector<std::unique_ptr<HandyController>> controllers;  // per candidate, best first
  };
  void Switch() noexcept;

  HandyController nominal_;
  ReconfigurationParams params_;
  std::vector<Reconfiguration> plan_;
  std::vector<Stage> stages_;
  ThrustAllocator full_;  // the whole vehicle's B, for tau = B u
  int active_ = 0;        // switches made
  bool offset_pending_ = false;
  ThrustVector last_u_;  // the last commands (full size)
  ThrustVector offset_;  // bumpless offset on the kept thrusters (reduced size)
  double offset_decay_ = 0.0;
};

}  // namespace handy
