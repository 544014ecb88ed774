#include "handy/control/blend_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"

namespace handy {
namespace {

// The one freed rotation of a solution's mask (DOFs 4..6), or -1.
int OnlyRotation(const DofMask& freed) {
  int dof = -1;
  for (int i = 0; i < 6; ++i) {
    if (freed(i) == 0.0) continue;
    if (i < 3 || dof >= 0) return -1;
    dof = i;
  }
  return dof;
}

}  // namespace

void ValidateBlendParams(const BlendParams& p) {
  FieldValidator("blend").Visit("", &p);  // signs, finite numbers (weight_rate may be +inf)
  if (!(p.weight <= 1.0)) {
    throw ConfigError("blend.weight", fmt::format("expected a number in [0, 1], got {}", p.weight));
  }
  if (OnlyRotation(p.second) < 0) {
    throw ConfigError(
        "blend.second",
        fmt::format("expected one rotation (roll, yaw or pitch), got {}", DofListString(p.second)));
  }
}

namespace {

// The checks that need the first solution as well.
const BlendParams& CheckedBlend(const BlendParams& p) {
  ValidateBlendParams(p);
  if (OnlyRotation(p.first) < 0) {
    throw ConfigError("solution",
                      "a blend needs a first solution that frees one rotation (roll, yaw or "
                      "pitch)");
  }
  if (p.first == p.second) {
    throw ConfigError("blend.second",
                      "expected one rotation other than the first solution's (e.g. yaw with "
                      "solution: roll)");
  }
  return p;
}

}  // namespace

BlendController::BlendController(std::shared_ptr<const VehicleModel> model,
                                 const HandyControllerParams& base, const BlendParams& p)
    : params_(CheckedBlend(p)),
      first_(model, With(base, p.first)),
      second_(model, With(base, p.second)),
      allocator_(model->params().thrusters) {
  first_dof_ = OnlyRotation(p.first);
  second_dof_ = OnlyRotation(p.second);
  // The task translation the vehicle lacks (the balance policy's sway term).
  lacking_dof_ = -1;
  const DofMask& h_OB = first_.solution().h_OB;
  for (int i = 0; i < 3; ++i) {
    if (base.task(i) != 0.0 && h_OB(i) == 0.0) {
      if (lacking_dof_ >= 0 && p.policy == BlendPolicy::kBalance) {
        throw ConfigError("blend.policy",
                          "the balance policy needs exactly one task translation that no "
                          "thruster gives; this vehicle lacks several");
      }
      lacking_dof_ = i;
    }
  }
  if (lacking_dof_ < 0) lacking_dof_ = 1;  // nothing lacking: the term only sees sway
  Reset();
}

void BlendController::Reset() noexcept {
  first_.Reset();
  second_.Reset();
  a_ = params_.weight;
  started_ = false;
}

double BlendController::TargetWeight(const ControlInput& in) const noexcept {
  const BlendParams& p = params_;
  if (p.policy == BlendPolicy::kConstant) return p.weight;
  const int i1 = first_dof_, i2 = second_dof_;
  const double x1 = Ssa(in.eta(i1) - in.ref.eta(i1)) / p.bound_first;
  const double x2 = Ssa(in.eta(i2) - in.ref.eta(i2)) / p.bound_second;
  const double q2_dot = in.nu(i2) - in.ref.eta_dot(i2);
  const double v = in.nu(lacking_dof_);
  const double turning = std::abs(in.ref.eta_dot(5)) > 1e-9 ? 1.0 : 0.0;  // [rad/s]
  const double z = p.bias + p.turn_bias * turning - p.first_gain * std::abs(x1) +
                   p.second_gain * std::abs(x2) + p.second_rate_gain * x2 * q2_dot +
                   p.cross_gain * x1 * x2 - p.sway_gain * x1 * v;
  return 1.0 / (1.0 + std::exp(-z));
}

void BlendController::Step(const ControlInput& in, double dt, ControlOutput* out) noexcept {
  const EulerTrig c = in.Trig();  // shared by both controllers
  HandyLawOutput l1, l2;
  first_.Law(in, c, &l1);
  second_.Law(in, c, &l2);
  if (params_.policy != BlendPolicy::kConstant) {
    const double target = TargetWeight(in);
    if (!started_) {
      a_ = target;
    } else {
      const double max_step = params_.weight_rate * dt;  // bumpless: |a_dot| bounded
      a_ += std::clamp(target - a_, -max_step, max_step);
    }
  }
  started_ = true;
  const double a = a_;
  if (a == 1.0) {  // exactly the first controller (and the second at a = 0), bit for bit
    out->tau_c = l1.tau_c;
    out->nu_c = l1.guidance.nu_c;
    out->nu_c_dot = l1.guidance.nu_c_dot;
  } else if (a == 0.0) {
    out->tau_c = l2.tau_c;
    out->nu_c = l2.guidance.nu_c;
    out->nu_c_dot = l2.guidance.nu_c_dot;
  } else {
    out->tau_c = a * l1.tau_c + (1.0 - a) * l2.tau_c;
    out->nu_c = a * l1.guidance.nu_c + (1.0 - a) * l2.guidance.nu_c;
    out->nu_c_dot = a * l1.guidance.nu_c_dot + (1.0 - a) * l2.guidance.nu_c_dot;
  }
  out->saturated = allocator_.Allocate(out->tau_c, &out->u);
  out->tau = allocator_.Wrench(out->u);
  if (out->saturated) return;  // both integrals freeze while a thruster saturates
  if (params_.integration == BlendIntegration::kWeighted) {
    first_.Advance(l1, a * dt);
    second_.Advance(l2, (1.0 - a) * dt);
  } else {
    first_.Advance(l1, dt);
    second_.Advance(l2, dt);
  }
}

}  // namespace handy
