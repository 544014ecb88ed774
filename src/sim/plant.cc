#include "handy/sim/plant.h"

#include <cmath>
#include <string>

#include "handy/common/error.h"
#include "handy/sim/plant_step.h"

namespace handy {

Plant::Plant(const VehicleModel& model, std::vector<ThrusterFault> faults, double h, bool own_model)
    : model_(model),
      faults_(std::move(faults)),
      h_(h),
      dynamics_(model.params().thrusters, h),
      own_model_(own_model) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    const ThrusterFault& f = faults_[i];
    const std::string key = "faults[" + std::to_string(i) + "]";
    if (f.thruster < 0 || f.thruster >= model_.num_thrusters()) {
      throw ConfigError(key + ".thruster", "expected a thruster index in [0, " +
                                               std::to_string(model_.num_thrusters()) + "), got " +
                                               std::to_string(f.thruster));
    }
    if (!(f.at >= 0.0) || !std::isfinite(f.at)) {
      throw ConfigError(key + ".at",
                        "expected a finite time >= 0 [s], got " + std::to_string(f.at));
    }
    if (!std::isfinite(f.force)) throw ConfigError(key + ".force", "expected a finite force [N]");
  }
  forces_differ_ = dynamics_.active() || !faults_.empty();
  F_.setZero(model_.num_thrusters());
}

void Plant::Reset(const Vector6& eta0, const Vector6& nu0) noexcept {
  x_.head<6>() = eta0;
  x_.tail<6>() = nu0;
  started_ = false;
}

void Plant::ApplyFaults(double t, ThrustVector* F) const noexcept {
  // Active from the instant `at` on, tolerant to the rounding of t_k = k h.
  for (const ThrusterFault& f : faults_) {
    if (t >= f.at - 1e-9 * h_) (*F)(f.thruster) = f.force;
  }
}

ThrustVector Plant::Forces(const ThrustVector& u, double t) const noexcept {
  if (!forces_differ_) return u;
  ThrustVector F = F_, F_start, F_mid, F_end;
  if (!started_) {
    for (int k = 0; k < static_cast<int>(F.size()); ++k) F(k) = dynamics_.Target(k, u(k));
  }
  dynamics_.Step(F, u, &F_start, &F_mid, &F_end);
  ApplyFaults(t, &F_start);
  return F_start;
}

void Plant::StepForces(const EulerTrig& c, const ThrustVector& u, double t,
                       const Vector3& current_ned, ThrustVector* F_t) noexcept {
  if (!forces_differ_) {  // the commanded forces, held over the step
    *F_t = u;
    x_ = PlantRk4Step(model_, x_, c, Wrench(u), current_ned, h_);
    return;
  }
  if (!started_) {  // the run starts with the thrusters at their first command's target
    for (int k = 0; k < static_cast<int>(F_.size()); ++k) F_(k) = dynamics_.Target(k, u(k));
    started_ = true;
  }
  ThrustVector F_mid, F_end;
  dynamics_.Step(F_, u, F_t, &F_mid, &F_end);
  ApplyFaults(t, F_t);
  ApplyFaults(t + 0.5 * h_, &F_mid);
  ApplyFaults(t + h_, &F_end);
  F_ = F_end;
  x_ = PlantRk4Step(model_, x_, c, Wrench(*F_t), Wrench(F_mid), Wrench(F_end), current_ned, h_);
}

}  // namespace handy
