// What the controller is given instead of the true state: the state plus Gaussian noise per
// DOF, taken `delay` control periods before (a measurement that reaches the controller late).
// Noise from Boost.Random: a normal_distribution (ziggurat) over mt19937_64 seeded with `seed`,
// so a seed gives the same run bit for bit. Measure is noexcept and allocation-free.
#pragma once

#include <array>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <cstdint>
#include <vector>

#include "handy/common/types.h"

namespace handy {

struct SensorConfig {
  Vector6 eta_sigma = Vector6::Zero();  ///< [m, m, m, rad, rad, rad] noise std. dev. on eta
  Vector6 nu_sigma = Vector6::Zero();   ///< [m/s, m/s, m/s, rad/s, rad/s, rad/s] on nu
  std::uint64_t seed = 1;               ///< of the noise generator
  int delay = 0;                        ///< [control periods] age of the measurement used

  /// Noise or a delay: the controller is not given the true state.
  bool enabled() const noexcept {
    return delay != 0 || !eta_sigma.isZero(0.0) || !nu_sigma.isZero(0.0);
  }
};

struct Measurement {
  Vector6 eta = Vector6::Zero();
  Vector6 nu = Vector6::Zero();
};

class Sensors {
 public:
  Sensors() = default;
  /// Throws ConfigError at sensors.noise.eta / sensors.noise.nu (a sigma not finite or < 0)
  /// or sensors.delay (< 0). Allocates the delay line.
  explicit Sensors(const SensorConfig& config);

  const SensorConfig& config() const noexcept { return config_; }
  /// Restarts the generator from the seed and empties the delay line.
  void Reset() noexcept;
  /// At a control instant: measures the true state (noise drawn now) and returns the
  /// measurement taken `delay` control instants before; until that many have been taken, the
  /// first one (the controller starts on the measurement of t = 0).
  const Measurement& Measure(const Vector6& eta, const Vector6& nu) noexcept;

 private:
  SensorConfig config_;
  boost::random::mt19937_64 generator_;
  boost::random::normal_distribution<double> normal_;
  // The DOFs with noise (sigma != 0) and their sigmas, in the order they draw: eta's, then nu's.
  std::array<int, 6> eta_dof_{}, nu_dof_{};
  std::array<double, 6> eta_sigma_{}, nu_sigma_{};
  int eta_noisy_ = 0, nu_noisy_ = 0;
  std::vector<Measurement> line_;  // ring of delay + 1 measurements
  size_t head_ = 0;                // where the next measurement goes
  long taken_ = 0;                 // measurements taken since Reset
};

}  // namespace handy
