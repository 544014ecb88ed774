#include "handy/control/inner_loop.h"

#include <fmt/format.h>
#include <cmath>

#include <string>

#include "handy/common/error.h"

namespace handy {
namespace {

double SignOf(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

void ValidateSuperTwisting(const SuperTwistingParams& p) {
  FieldValidator("super_twisting").Visit("", &p);
  for (int i = 0; i < 6; ++i) {
    if (p.alpha(i) < p.alpha_min(i)) {
      throw ConfigError(
          fmt::format("super_twisting.alpha[{}]", i),
          fmt::format("expected alpha >= alpha_min ({}), got {}", p.alpha_min(i), p.alpha(i)));
    }
  }
}

InnerLoopLaw::InnerLoopLaw(InnerLoop kind, const Vector6& K, const DofMask& h_OB,
                           const SlidingModeParams& sliding_mode,
                           const SuperTwistingParams& super_twisting)
    : kind_(kind), K_(K), robust_(h_OB), sm_(sliding_mode), st_(super_twisting) {
  if (kind_ == InnerLoop::kSlidingMode) FieldValidator("sliding_mode").Visit("", &sm_);
  if (kind_ == InnerLoop::kSuperTwisting) ValidateSuperTwisting(st_);
  Reset();
}

void InnerLoopLaw::Reset() noexcept {
  state_.w.setZero();
  state_.alpha = kind_ == InnerLoop::kSuperTwisting ? st_.alpha : Vector6::Zero();
}

Vector6 InnerLoopLaw::Beta() const noexcept {
  const Vector6& e = st_.epsilon;
  return 2.0 * e.cwiseProduct(state_.alpha) + st_.lambda + 4.0 * e.cwiseProduct(e);
}

Vector6 InnerLoopLaw::Correction(const Vector6& s) const noexcept {
  Vector6 a = -K_.cwiseProduct(s);  // eq. (12); kept on the DOFs no thruster acts on
  switch (kind_) {
    case InnerLoop::kFeedbackLinearizing:
      break;
    case InnerLoop::kSlidingMode:
      for (int i = 0; i < 6; ++i) {
        if (robust_(i) == 0.0) continue;
        const double x = s(i) / sm_.boundary_layer(i);  // sat(s / Phi)
        a(i) = -sm_.gain(i) * (x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x));
      }
      break;
    case InnerLoop::kSuperTwisting:
      for (int i = 0; i < 6; ++i) {
        if (robust_(i) == 0.0) continue;
        a(i) = -state_.alpha(i) * std::sqrt(std::abs(s(i))) * SignOf(s(i)) + state_.w(i);
      }
      break;
  }
  return a;
}

void InnerLoopLaw::Advance(const Vector6& s, double dt) noexcept {
  if (kind_ != InnerLoop::kSuperTwisting) return;
  const Vector6 beta = Beta();  // with alpha at t_k
  for (int i = 0; i < 6; ++i) {
    if (robust_(i) == 0.0) continue;
    state_.w(i) -= dt * 0.5 * beta(i) * SignOf(s(i));
    const double a =
        state_.alpha(i) + dt * st_.alpha_rate(i) * SignOf(std::abs(s(i)) - st_.band(i));
    state_.alpha(i) = a < st_.alpha_min(i) ? st_.alpha_min(i) : a;
  }
}

void CheckInnerLoopSampling(InnerLoop kind, const SlidingModeParams& sm, double dt) {
  if (kind != InnerLoop::kSlidingMode) return;
  for (int i = 0; i < 6; ++i) {
    const double slope = sm.gain(i) / sm.boundary_layer(i);
    if (slope * dt > 1.0) {
      throw ConfigError(fmt::format("sliding_mode.gain[{}]", i),
                        fmt::format("gain / boundary_layer = {} 1/s exceeds 1/dt = {} 1/s: the "
                                    "sampled law would overshoot its boundary layer; lower the "
                                    "gain or widen the layer",
                                    slope, 1.0 / dt));
    }
  }
}

Vector6 InnerLoopWrench(const VehicleModel& model, const EulerTrig& c, const Vector6& nu,
                        const Vector6& nu_c_dot, const Vector6& a) noexcept {
  return model.M() * (nu_c_dot + a) + model.Coriolis(nu) + model.Damping(nu) + model.Restoring(c);
}

}  // namespace handy
