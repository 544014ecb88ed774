// Curvature-continuous turns: sin^2 easements between a rail and a circular arc.
//
// An easement of length L takes the path's curvature from kappa_0 to kappa_1 as
//
//   kappa(s) = kappa_0 + (kappa_1 - kappa_0) sin^2(pi s / (2 L)),        0 <= s <= L,
//
// so that kappa and its slope dkappa/ds are both continuous where it meets a line or an arc
// (dkappa/ds = 0 at both ends). A clothoid (kappa linear in s) makes the curvature continuous
// but its slope jumps, and with it the yaw acceleration of the reference. At constant speed U
// the reference's yaw rate r_d = kappa U and yaw acceleration kappa' U^2 are then continuous
// everywhere, as the anticipation term of paper eq. (14) wants (section 3.1: "at least C2").
//
// Heading and curvature are in closed form; the position, the integral of [cos psi, sin psi]
// ds (a Fresnel-like integral without a closed form), by Gauss-Legendre quadrature: the
// easement is cut into kEasementKnots intervals whose end points are computed once, and a point
// inside an interval adds a 7-point rule from the interval's start (Boost.Math). On one
// interval the heading turns by at most pi / kEasementKnots, where the 7-point rule is exact to
// rounding (tested against a 30-point composite rule: below 1e-14 m).
#pragma once

#include <array>

#include "handy/common/types.h"

namespace handy {

/// Number of quadrature intervals of an easement (their end points are precomputed).
inline constexpr int kEasementKnots = 16;

/// The shape of one easement: curvature kappa0 -> kappa1 over `length`, starting at heading psi0.
struct EasementShape {
  double heading = 0.0;        ///< [rad] psi0, heading at the start
  double curvature = 0.0;      ///< [1/m] kappa0, at the start
  double end_curvature = 0.0;  ///< [1/m] kappa1, at the end
  double length = 0.0;         ///< [m] L > 0

  /// [1/m] kappa(s), s the local station [m].
  double Curvature(double s) const noexcept;
  /// [1/m^2] dkappa/ds = (kappa1 - kappa0) pi / (2 L) sin(pi s / L).
  double CurvatureRate(double s) const noexcept;
  /// [rad] psi(s) = psi0 + kappa0 s + (kappa1 - kappa0) (s/2 - L/(2 pi) sin(pi s / L)), the
  /// integral of kappa.
  double Heading(double s) const noexcept;
  /// [m] the displacement from station a to station b, integral of [cos psi, sin psi] ds, by
  /// the 7-point Gauss-Legendre rule (accurate where the heading turns by little over [a, b]:
  /// use it through EasementKnots).
  Vector2 Displacement(double a, double b) const noexcept;
};

/// Displacements from the start to the end of each quadrature interval: knots[k] at station
/// k L / kEasementKnots (knots[0] = 0, knots[kEasementKnots] the whole easement's).
using EasementKnots = std::array<Vector2, kEasementKnots + 1>;
/// All knots zero (what a line or an arc carries).
inline EasementKnots ZeroEasementKnots() noexcept {
  EasementKnots k;
  k.fill(Vector2::Zero());
  return k;
}
EasementKnots ComputeEasementKnots(const EasementShape& e) noexcept;

/// [m] displacement from the easement's start to local station s in [0, L], from the knots.
Vector2 EasementDisplacement(const EasementShape& e, const EasementKnots& knots, double s) noexcept;

/// A turn of a lawnmower scan with eased junctions: easement (0 -> kappa), circular arc
/// (kappa), easement (kappa -> 0), symmetric about its middle, so that it turns by pi, shifts
/// the next rail sideways by `spacing` and ends at the along-track station where it started
/// (the rails keep their length and line up as with semicircles).
struct EasedTurn {
  double spacing = 0.0;            ///< [m] W, the rail spacing (2 turn_radius)
  double easement_length = 0.0;    ///< [m] L_t, each of the two easements
  double peak_curvature = 0.0;     ///< [1/m] kappa of the middle arc, > 0
  double equivalent_radius = 0.0;  ///< [m] 1 / peak_curvature (a semicircle has W / 2)
  double arc_length = 0.0;         ///< [m] of the middle arc: pi R - L_t (heading pi - L_t / R)
  double length = 0.0;             ///< [m] of the whole turn: 2 L_t + arc_length
};

/// Solves for the peak curvature of an eased turn of rail spacing W and easement length L_t.
/// Each easement turns the heading by L_t / (2 R), so the arc turns by pi - L_t / R >= 0, and
/// the sideways shift W(R) = 2 (Y_t(R) + R cos(L_t / (2 R))) (Y_t: the easement's own shift)
/// grows with R from W_min = W(L_t / pi) (no arc left) to infinity: the root is unique and
/// bracketed (TOMS 748, Boost.Math), to full double precision. Throws ConfigError at
/// `easement_length` when L_t <= 0 or the easement cannot fit (W < W_min: L_t above
/// MaxEasementLength), and at `turn_radius` when W <= 0.
EasedTurn SolveEasedTurn(double spacing, double easement_length);

/// [m] the longest easement an eased turn of rail spacing W can have (no arc left between its
/// two easements): W / (2 c) with c = W_min / (2 L_t) = 0.38864... (independent of W).
double MaxEasementLength(double spacing);

}  // namespace handy
