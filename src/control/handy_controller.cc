#include "handy/control/handy_controller.h"

#include <fmt/format.h>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"

namespace handy {

HandySolution ResolveHandySolution(const VehicleModel& model, const HandyControllerParams& p) {
  HandySolution s;
  s.h_OB = ActuatedDofs(model.B());
  s.h_E = ControlledAtE(p.task, s.h_OB, p.freed_rotations);
  for (int i = 0; i < 6; ++i) {
    if (p.freed_rotations(i) != 0.0 && (i < 3 || s.h_OB(i) == 0.0)) {
      throw DesignRuleError(
          DesignRule::kRule2, "freed_rotations",
          fmt::format("{} cannot compensate: it is not an actuated rotation of this vehicle "
                      "(actuated: {}; rule 2)",
                      kDofNames[static_cast<size_t>(i)], DofListString(s.h_OB)));
    }
  }
  if (p.freed_rotations.isZero()) {
    s.H = Matrix6(s.h_OB.asDiagonal());  // no compensation: H drops what is not actuated
    return s;
  }
  CheckDesignRules(s.h_OB, s.h_E, p.tracking_point);
  s.H = p.exact_H ? ExactHandyMatrix(s.h_OB, s.h_E, p.tracking_point)
                  : HandyMatrixAlgorithm1(s.h_OB, s.h_E, p.tracking_point);
  return s;
}

HandyController::HandyController(std::shared_ptr<const VehicleModel> model,
                                 const HandyControllerParams& p)
    : model_(std::move(model)), params_(p) {
  ValidateFields(p);  // gains > 0 (Ki >= 0: paper section 3.1), finite E, task a 0/1 mask
  ValidateSuperTwisting(p.super_twisting);  // alpha >= alpha_min, whatever the inner loop
  solution_ = ResolveHandySolution(*model_, p);
  guidance_ = KinematicGuidance(p.tracking_point, solution_.H, solution_.h_E, p.Kp, p.Ki);
  allocator_ = ThrustAllocator(model_->params().thrusters);
  inner_ = InnerLoopLaw(p.inner_loop, p.K, solution_.h_OB, p.sliding_mode, p.super_twisting);
  if (!(p.bounded.angle < kPi / 2.0)) {
    throw ConfigError("bounded.angle_deg", fmt::format("expected a bound below 90 deg (0: off), "
                                                       "got {}",
                                                       Deg(p.bounded.angle)));
  }
  if (p.bounded.active()) {
    if (p.freed_rotations.isZero()) {
      throw ConfigError("bounded",
                        "bounds a compensating rotation: needs a solution that frees one");
    }
    guidance_.set_bound(p.bounded, p.freed_rotations);
  }
}

Vector6 FeedbackLinearizingWrench(const VehicleModel& model, const Vector6& eta, const Vector6& nu,
                                  const Vector6& nu_c, const Vector6& nu_c_dot,
                                  const Vector6& K) noexcept {
  return FeedbackLinearizingWrench(model, EulerTrig(eta.tail<3>()), nu, nu_c, nu_c_dot, K);
}

Vector6 FeedbackLinearizingWrench(const VehicleModel& model, const EulerTrig& c, const Vector6& nu,
                                  const Vector6& nu_c, const Vector6& nu_c_dot,
                                  const Vector6& K) noexcept {
  return model.M() * (nu_c_dot + K.cwiseProduct(nu_c - nu)) + model.Coriolis(nu) +
         model.Damping(nu) + model.Restoring(c);
}

void HandyController::Law(const ControlInput& in, const EulerTrig& c,
                          HandyLawOutput* out) const noexcept {
  GuidanceOutput& g = out->guidance;
  guidance_.Evaluate(in.ref, in.eta, c, in.nu, chi_, &g);
  out->s = in.nu - g.nu_c;
  if (inner_.kind() == InnerLoop::kFeedbackLinearizing) {
    out->tau_c = FeedbackLinearizingWrench(*model_, c, in.nu, g.nu_c, g.nu_c_dot, params_.K);
  } else {
    out->tau_c = InnerLoopWrench(*model_, c, in.nu, g.nu_c_dot, inner_.Correction(out->s));
  }
}

void HandyController::Advance(const HandyLawOutput& law, double dt) noexcept {
  if (!law.guidance.limited) chi_ += dt * law.guidance.e;  // forward Euler; frozen while bounded
  inner_.Advance(law.s, dt);
}

void HandyController::Step(const ControlInput& in, double dt, ControlOutput* out) noexcept {
  const EulerTrig c = in.Trig();  // shared by the guidance and the inner loop
  HandyLawOutput law;
  Law(in, c, &law);
  out->nu_c = law.guidance.nu_c;
  out->nu_c_dot = law.guidance.nu_c_dot;
  out->tau_c = law.tau_c;
  out->saturated = allocator_.Allocate(out->tau_c, &out->u);
  out->tau = allocator_.Wrench(out->u);
  if (!out->saturated) Advance(law, dt);  // frozen while saturated
}

}  // namespace handy
