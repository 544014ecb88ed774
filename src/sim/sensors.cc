#include "handy/sim/sensors.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "handy/common/error.h"

namespace handy {
namespace {

void CheckSigmas(const Vector6& sigma, const char* key) {
  for (int i = 0; i < 6; ++i) {
    if (!(sigma(i) >= 0.0) || !std::isfinite(sigma(i))) {
      throw ConfigError(
          std::string(key) + "[" + std::to_string(i) + "]",
          "expected a finite standard deviation >= 0, got " + fmt::format("{}", sigma(i)));
    }
  }
}

}  // namespace

Sensors::Sensors(const SensorConfig& config) : config_(config) {
  CheckSigmas(config_.eta_sigma, "sensors.noise.eta");
  CheckSigmas(config_.nu_sigma, "sensors.noise.nu");
  if (config_.delay < 0) {
    throw ConfigError("sensors.delay", "expected a whole number of control periods >= 0, got " +
                                           std::to_string(config_.delay));
  }
  for (int i = 0; i < 6; ++i) {
    if (config_.eta_sigma(i) != 0.0) {
      eta_dof_[static_cast<size_t>(eta_noisy_)] = i;
      eta_sigma_[static_cast<size_t>(eta_noisy_++)] = config_.eta_sigma(i);
    }
    if (config_.nu_sigma(i) != 0.0) {
      nu_dof_[static_cast<size_t>(nu_noisy_)] = i;
      nu_sigma_[static_cast<size_t>(nu_noisy_++)] = config_.nu_sigma(i);
    }
  }
  line_.resize(static_cast<size_t>(config_.delay) + 1);
  Reset();
}

void Sensors::Reset() noexcept {
  generator_.seed(config_.seed);
  normal_.reset();
  head_ = 0;
  taken_ = 0;
}

// Flattened: the twelve draws inlined into the loops (the ziggurat's registers saved once a
// measurement instead of once a draw; the same code, the same numbers).
[[gnu::flatten]] const Measurement& Sensors::Measure(const Vector6& eta,
                                                     const Vector6& nu) noexcept {
  Measurement& m = line_[head_];
  m.eta = eta;
  m.nu = nu;
  // Only the DOFs with noise draw a number, in the order x, y, z, phi, theta, psi, u, ..., r
  // (the lists made by the constructor: no test of the sigmas here).
  for (size_t j = 0; j < static_cast<size_t>(eta_noisy_); ++j) {
    m.eta(eta_dof_[j]) += eta_sigma_[j] * normal_(generator_);
  }
  for (size_t j = 0; j < static_cast<size_t>(nu_noisy_); ++j) {
    m.nu(nu_dof_[j]) += nu_sigma_[j] * normal_(generator_);
  }
  head_ = head_ + 1 == line_.size() ? 0 : head_ + 1;
  ++taken_;
  // The ring holds the last delay + 1 measurements; head_ is now the oldest, taken `delay`
  // control instants before this one. Until the ring is full the first one stays at index 0.
  return taken_ <= config_.delay ? line_[0] : line_[head_];
}

}  // namespace handy
