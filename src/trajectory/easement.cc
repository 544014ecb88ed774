#include "handy/trajectory/easement.h"

#include <fmt/format.h>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <complex>
#include <cstdint>

#include "handy/common/angles.h"
#include "handy/common/error.h"

namespace handy {
namespace {

using Gauss7 = boost::math::quadrature::gauss<double, 7>;

}  // namespace

double EasementShape::Curvature(double s) const noexcept {
  const double x = std::sin(0.5 * kPi * s / length);
  return curvature + (end_curvature - curvature) * x * x;
}

double EasementShape::CurvatureRate(double s) const noexcept {
  // d/ds sin^2(pi s / (2L)) = pi / (2L) sin(pi s / L).
  return (end_curvature - curvature) * (0.5 * kPi / length) * std::sin(kPi * s / length);
}

double EasementShape::Heading(double s) const noexcept {
  // Integral of sin^2(pi s / (2L)) from 0 to s: s/2 - L/(2 pi) sin(pi s / L).
  return heading + curvature * s +
         (end_curvature - curvature) * (0.5 * s - 0.5 * length / kPi * std::sin(kPi * s / length));
}

Vector2 EasementShape::Displacement(double a, double b) const noexcept {
  if (!(b > a)) return Vector2::Zero();
  // The tangent as a complex number e^{i psi}: one quadrature for both coordinates.
  const std::complex<double> d =
      Gauss7::integrate([this](double s) { return std::polar(1.0, Heading(s)); }, a, b);
  return Vector2(d.real(), d.imag());
}

EasementKnots ComputeEasementKnots(const EasementShape& e) noexcept {
  EasementKnots k;
  k[0] = Vector2::Zero();
  const double h = e.length / kEasementKnots;
  for (int i = 0; i < kEasementKnots; ++i) {
    const double b = i + 1 == kEasementKnots ? e.length : (i + 1) * h;
    k[static_cast<size_t>(i + 1)] = k[static_cast<size_t>(i)] + e.Displacement(i * h, b);
  }
  return k;
}

Vector2 EasementDisplacement(const EasementShape& e, const EasementKnots& knots,
                             double s) noexcept {
  const double h = e.length / kEasementKnots;
  int i = static_cast<int>(s / h);
  if (i < 0) i = 0;
  if (i > kEasementKnots - 1) i = kEasementKnots - 1;
  return knots[static_cast<size_t>(i)] + e.Displacement(i * h, s);
}

namespace {

/// The sideways shift of an eased turn of peak radius R (heading 0 -> pi, starboard).
double TurnSpacing(double R, double Lt) {
  const EasementShape entry{0.0, 0.0, 1.0 / R, Lt};
  const double Yt = ComputeEasementKnots(entry)[kEasementKnots].y();
  // Entry easement, then the arc from heading Lt/(2R) to pi/2 (shift R cos(Lt/(2R))), and the
  // mirror image of both.
  return 2.0 * (Yt + R * std::cos(0.5 * Lt / R));
}

}  // namespace

double MaxEasementLength(double spacing) {
  // With R = L_t / pi no arc is left and W_min = 2 c L_t, c independent of L_t (the heading
  // is a function of s / L_t alone): compute c on L_t = 1.
  const double c = 0.5 * TurnSpacing(1.0 / kPi, 1.0);
  return spacing / (2.0 * c);
}

EasedTurn SolveEasedTurn(double spacing, double easement_length) {
  const double W = spacing, Lt = easement_length;
  if (!(W > 0.0) || !std::isfinite(W)) {
    throw ConfigError("turn_radius", "expected a positive radius [m]");
  }
  if (!(Lt > 0.0) || !std::isfinite(Lt)) {
    throw ConfigError("easement_length",
                      fmt::format("expected a finite length > 0 [m], got {}", Lt));
  }
  const double Lmax = MaxEasementLength(W);
  if (Lt > Lmax) {
    // Rounded down, so that the length printed fits.
    throw ConfigError(
        "easement_length",
        fmt::format("expected a length of at most {:.4f} m for the rail spacing 2 turn_radius = "
                    "{} m (the easements cannot fit: with {} m the turn shifts the next rail by "
                    "at least {:.4f} m), got {} m",
                    std::floor(Lmax * 1e4) / 1e4, W, Lt, W * Lt / Lmax, Lt));
  }
  // W(R) grows from W(L_t / pi) <= W to W(W + L_t) > W (2 R cos(L_t / (2R)) >= 2R - L_t^2 /
  // (4R) there, and the easements' own shift is >= 0).
  const double lo = Lt / kPi, hi = W + Lt;
  const auto f = [&](double R) { return TurnSpacing(R, Lt) - W; };
  double R = lo;
  const double f_lo = f(lo);
  if (f_lo < 0.0) {
    std::uintmax_t iterations = 200;
    const auto root = boost::math::tools::toms748_solve(
        f, lo, hi, f_lo, f(hi), boost::math::tools::eps_tolerance<double>(), iterations);
    // The better end of the final bracket.
    R = std::abs(f(root.first)) <= std::abs(f(root.second)) ? root.first : root.second;
  }
  EasedTurn t;
  t.spacing = W;
  t.easement_length = Lt;
  t.equivalent_radius = R;
  t.peak_curvature = 1.0 / R;
  t.arc_length = std::max(0.0, kPi * R - Lt);
  t.length = 2.0 * Lt + t.arc_length;
  return t;
}

}  // namespace handy
