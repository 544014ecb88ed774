// The force a thruster produces from the force it is commanded (the plant's side of the
// allocation, paper eq. 11). Per thruster, in this order: the dead band (a command with
// |u| < dead_band gives no force), the limits [min, max], then the first-order lag
// F_dot = (u - F) / T with |F_dot| <= rate_limit. The command is held over a step (zero-order
// hold), so the response has a closed form: linear at the rate limit while |u - F| > T R, then
// the exponential u - (u - F) exp(-s / T). It is evaluated exactly at the instants the RK4 stages
// need (the start, the middle and the end of the step), for any T, also T much below the step,
// instead of integrating an extra state.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "handy/actuation/thrusters.h"

namespace handy {

/// Throws ConfigError at "thrusters[k] (NAME).time_constant" (rate_limit, dead_band) unless
/// every time constant is finite and >= 0, every rate limit > 0 (infinity: none) and every dead
/// band finite and >= 0.
void ValidateThrusterResponse(const std::vector<Thruster>& thrusters);

/// Force [N] after a time s >= 0 [s] from the force F0 [N], the target u [N] held, for a time
/// constant T >= 0 [s] and a rate limit R > 0 [N/s] (infinity: none). T = 0 without a rate
/// limit is instant: u for every s, s = 0 included.
double ThrusterResponse(double F0, double u, double T, double R, double s) noexcept;

/// The response of every thruster of a vehicle over steps of h. Built once (precomputes the
/// exponentials of the step, allocates nothing afterwards); Step is noexcept and allocation-free.
class ThrusterDynamics {
 public:
  ThrusterDynamics() = default;
  /// Throws ConfigError as ValidateThrusterResponse, or at simulation.dt unless h > 0.
  ThrusterDynamics(const std::vector<Thruster>& thrusters, double h);

  /// Some thruster's force differs from its command (a lag, a rate limit or a dead band).
  bool active() const noexcept { return active_; }
  int num_thrusters() const noexcept { return n_; }
  double step() const noexcept { return h_; }

  /// The target of a command: 0 inside the dead band, else the command clamped to [min, max].
  double Target(int k, double u) const noexcept {
    const size_t i = static_cast<size_t>(k);
    if (std::abs(u) < dead_band_[i]) return 0.0;
    return u < min_[i] ? min_[i] : (u > max_[i] ? max_[i] : u);
  }

  /// Forces over one step [t, t + h] from the forces F at t, with the commands u held: at the
  /// start (F, or the target at once for an instant thruster), the middle and the end.
  void Step(const ThrustVector& F, const ThrustVector& u, ThrustVector* F_start,
            ThrustVector* F_mid, ThrustVector* F_end) const noexcept;

 private:
  enum class Kind : std::uint8_t { kInstant, kLag, kGeneral };
  int n_ = 0;
  double h_ = 0.0;
  bool active_ = false;
  std::array<Kind, kMaxThrusters> kind_{};
  std::array<double, kMaxThrusters> T_{}, R_{}, dead_band_{}, min_{}, max_{};
  // exp(-h / (2 T)) and exp(-h / T), for the lag without a rate limit.
  std::array<double, kMaxThrusters> decay_mid_{}, decay_end_{};
};

}  // namespace handy
