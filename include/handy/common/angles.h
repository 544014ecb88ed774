// Angle helpers.
#pragma once

#include <cmath>
#include <numbers>

namespace handy {

inline constexpr double kPi = std::numbers::pi;

/// Smallest signed angle, ssa(a) = mod(a + pi, 2 pi) - pi, in [-pi, pi)
/// (Fossen 2021, MSS ssa.m; docs/conventions.md section 1).
inline double Ssa(double a) noexcept {
  if (a >= -kPi && a < kPi) return a;  // the common case, without fmod
  double r = std::fmod(a + kPi, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  return r - kPi;
}

inline constexpr double Deg(double rad) noexcept { return rad * 180.0 / kPi; }
inline constexpr double Rad(double deg) noexcept { return deg * kPi / 180.0; }

}  // namespace handy
