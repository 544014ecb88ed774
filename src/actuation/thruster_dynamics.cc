#include "handy/actuation/thruster_dynamics.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "handy/common/error.h"

namespace handy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Key(size_t k, const Thruster& t, const char* field) {
  std::string key = "thrusters[" + std::to_string(k) + "]";
  if (!t.name.empty()) key += " (" + t.name + ")";
  return key + "." + field;
}

}  // namespace

void ValidateThrusterResponse(const std::vector<Thruster>& thrusters) {
  for (size_t k = 0; k < thrusters.size(); ++k) {
    const Thruster& t = thrusters[k];
    if (!(t.time_constant >= 0.0) || !std::isfinite(t.time_constant)) {
      throw ConfigError(Key(k, t, "time_constant"),
                        "expected a finite time constant >= 0 [s] (0: instant), got " +
                            fmt::format("{}", t.time_constant));
    }
    if (!(t.rate_limit > 0.0)) {
      throw ConfigError(Key(k, t, "rate_limit"),
                        "expected a rate limit > 0 [N/s] (none: leave it out), got " +
                            fmt::format("{}", t.rate_limit));
    }
    if (!(t.dead_band >= 0.0) || !std::isfinite(t.dead_band)) {
      throw ConfigError(
          Key(k, t, "dead_band"),
          "expected a finite dead band >= 0 [N] (0: none), got " + fmt::format("{}", t.dead_band));
    }
  }
}

double ThrusterResponse(double F0, double u, double T, double R, double s) noexcept {
  const double e0 = u - F0;  // F_dot = clamp(e / T, -R, R) with e = u - F
  if (T == 0.0) {
    if (R == kInf) return u;  // instant
    const double d = R * s;   // at the rate limit until the target is reached
    return std::abs(e0) <= d ? u : F0 + std::copysign(d, e0);
  }
  const double band = R * T;  // below |e| = R T the lag alone sets the rate
  if (!(std::abs(e0) > band)) return u - e0 * std::exp(-s / T);
  const double s1 = (std::abs(e0) - band) / R;  // end of the rate-limited phase
  if (s <= s1) return F0 + std::copysign(R * s, e0);
  return u - std::copysign(band, e0) * std::exp(-(s - s1) / T);
}

ThrusterDynamics::ThrusterDynamics(const std::vector<Thruster>& thrusters, double h)
    : n_(static_cast<int>(thrusters.size())), h_(h) {
  if (thrusters.size() > static_cast<size_t>(kMaxThrusters)) {
    throw ConfigError("thrusters", "at most " + std::to_string(kMaxThrusters) + " thrusters");
  }
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw ConfigError("simulation.dt", "expected a time step > 0 [s]");
  }
  ValidateThrusterResponse(thrusters);
  for (size_t k = 0; k < thrusters.size(); ++k) {
    const Thruster& t = thrusters[k];
    T_[k] = t.time_constant;
    R_[k] = t.rate_limit;
    dead_band_[k] = t.dead_band;
    min_[k] = t.min_force;
    max_[k] = t.max_force;
    if (t.rate_limit != kInf) {
      kind_[k] = Kind::kGeneral;
    } else if (t.time_constant > 0.0) {
      kind_[k] = Kind::kLag;
      decay_mid_[k] = std::exp(-0.5 * h / t.time_constant);
      decay_end_[k] = std::exp(-h / t.time_constant);
    } else {
      kind_[k] = Kind::kInstant;
    }
    active_ = active_ || t.has_dynamics();
  }
}

void ThrusterDynamics::Step(const ThrustVector& F, const ThrustVector& u, ThrustVector* F_start,
                            ThrustVector* F_mid, ThrustVector* F_end) const noexcept {
  F_start->resize(n_);
  F_mid->resize(n_);
  F_end->resize(n_);
  for (int k = 0; k < n_; ++k) {
    const size_t i = static_cast<size_t>(k);
    const double target = Target(k, u(k)), f = F(k);
    switch (kind_[i]) {
      case Kind::kInstant:
        (*F_start)(k) = (*F_mid)(k) = (*F_end)(k) = target;
        break;
      case Kind::kLag:  // the exponential with the step's decay factors precomputed
        (*F_start)(k) = f;
        (*F_mid)(k) = target + (f - target) * decay_mid_[i];
        (*F_end)(k) = target + (f - target) * decay_end_[i];
        break;
      case Kind::kGeneral:
        (*F_start)(k) = f;
        (*F_mid)(k) = ThrusterResponse(f, target, T_[i], R_[i], 0.5 * h_);
        (*F_end)(k) = ThrusterResponse(f, target, T_[i], R_[i], h_);
        break;
    }
  }
}

}  // namespace handy
