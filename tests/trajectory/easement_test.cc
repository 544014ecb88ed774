// Eased junctions (trajectory/easement.h): the sin^2 easement, the solve for an eased turn's
// peak curvature, and the seabed scan built with them: rails and spacing kept, position,
// heading, curvature and curvature rate continuous at every junction, eta_d and its derivatives
// against central finite differences, positions against an independent quadrature, projection.
#include "handy/trajectory/easement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/trajectory/trajectory.h"

namespace handy {
namespace {

SeabedScanParams EasedScan(double easement_length = 1.0) {
  SeabedScanParams p;
  p.junctions = Junctions::kEased;
  p.easement_length = easement_length;
  return p;
}

/// Integral of [cos psi, sin psi] over [0, s] of an easement by composite Simpson in long double
/// with 20,000 panels (error ~ h^4 |psi'|^4 / 180 < 1e-17 m): independent of the Gauss-Legendre
/// knots it checks.
Vector2 SimpsonDisplacement(const EasementShape& e, double s) {
  const int n = 20000;
  const long double h = static_cast<long double>(s) / n;
  long double x = 0.0L, y = 0.0L;
  for (int i = 0; i <= n; ++i) {
    const double si = static_cast<double>(h * i);
    const long double w = (i == 0 || i == n) ? 1.0L : (i % 2 ? 4.0L : 2.0L);
    const long double psi = e.Heading(si);
    x += w * std::cos(psi);
    y += w * std::sin(psi);
  }
  return Vector2(static_cast<double>(x * h / 3.0L), static_cast<double>(y * h / 3.0L));
}

TEST(Easement, ShapeInClosedForm) {
  const EasementShape e{0.3, 0.0, 0.5, 2.0};
  // Curvature from kappa0 to kappa1 with zero slope at both ends.
  EXPECT_DOUBLE_EQ(e.Curvature(0.0), 0.0);
  EXPECT_NEAR(e.Curvature(2.0), 0.5, 1e-16);
  EXPECT_NEAR(e.Curvature(1.0), 0.25, 1e-16);
  EXPECT_DOUBLE_EQ(e.CurvatureRate(0.0), 0.0);
  EXPECT_NEAR(e.CurvatureRate(2.0), 0.0, 1e-16);
  EXPECT_NEAR(e.CurvatureRate(1.0), 0.5 * kPi / 4.0, 1e-15);  // peak (kappa1 - kappa0) pi / (2L)
  // Heading gain over the easement: (kappa0 + kappa1) L / 2.
  EXPECT_NEAR(e.Heading(2.0) - 0.3, 0.5, 1e-15);
  // dpsi/ds = kappa and dkappa/ds = the rate, by central differences.
  const double h = 1e-5;
  for (double s : {0.1, 0.7, 1.3, 1.9}) {
    EXPECT_NEAR((e.Heading(s + h) - e.Heading(s - h)) / (2 * h), e.Curvature(s), 1e-10);
    EXPECT_NEAR((e.Curvature(s + h) - e.Curvature(s - h)) / (2 * h), e.CurvatureRate(s), 1e-10);
  }
}

TEST(Easement, PositionsByQuadratureTo1e12) {
  // The paper task's eased turn and the longest easement the 3 m spacing allows (the heading
  // turns by pi/2 in each easement), entry and exit shapes.
  for (const double Lt : {1.0, MaxEasementLength(3.0)}) {
    const EasedTurn turn = SolveEasedTurn(3.0, Lt);
    for (const EasementShape& e : {EasementShape{0.0, 0.0, turn.peak_curvature, Lt},
                                   EasementShape{kPi / 2, turn.peak_curvature, 0.0, Lt}}) {
      const EasementKnots k = ComputeEasementKnots(e);
      double worst = 0.0;
      for (int i = 0; i <= 100; ++i) {
        const double s = Lt * i / 100.0;
        worst = std::max(worst, (EasementDisplacement(e, k, s) - SimpsonDisplacement(e, s)).norm());
      }
      EXPECT_LT(worst, 1e-12) << "L_t = " << Lt;
    }
  }
}

TEST(Easement, EasedTurnKeepsTheSpacing) {
  // Rail spacing 3 m (the paper task), easement 1 m: R = 1.48409 m (numpy, 40-point
  // Gauss-Legendre and bisection: 1.4840864041).
  const EasedTurn t = SolveEasedTurn(3.0, 1.0);
  EXPECT_NEAR(t.equivalent_radius, 1.4840864041, 1e-9);
  EXPECT_DOUBLE_EQ(t.peak_curvature, 1.0 / t.equivalent_radius);
  EXPECT_NEAR(t.arc_length, kPi * t.equivalent_radius - 1.0, 1e-14);
  EXPECT_NEAR(t.length, kPi * t.equivalent_radius + 1.0, 1e-14);
  // Rail spacing 4 m: easements of 0.5, 1.0, 1.5 m need R = 1.997, 1.988, 1.973 m and turns of
  // 6.77, 7.25, 7.70 m (a semicircle: 6.28 m).
  const double R4[] = {1.997, 1.988, 1.973}, L4[] = {6.77, 7.25, 7.70};
  for (int i = 0; i < 3; ++i) {
    const EasedTurn t4 = SolveEasedTurn(4.0, 0.5 * (i + 1));
    EXPECT_NEAR(t4.equivalent_radius, R4[i], 5e-4);
    EXPECT_NEAR(t4.length, L4[i], 5e-3);
  }
  // A short easement tends to the semicircle.
  EXPECT_NEAR(SolveEasedTurn(3.0, 1e-6).equivalent_radius, 1.5, 1e-6);
  // The longest easement leaves no arc: c = 0.388643 (W = 2 c L_t).
  EXPECT_NEAR(3.0 / (2.0 * MaxEasementLength(3.0)), 0.388643, 1e-6);
  EXPECT_NEAR(SolveEasedTurn(3.0, MaxEasementLength(3.0)).arc_length, 0.0, 1e-9);
}

TEST(Easement, EasementThatCannotFitIsRefused) {
  const double Lmax = MaxEasementLength(3.0);  // 3.86 m
  try {
    SolveEasedTurn(3.0, 4.0);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "easement_length");
    EXPECT_NE(e.message().find("the easements cannot fit"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("at most 3.8595 m for the rail spacing 2 turn_radius = 3 m"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.message().find("got 4 m"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(SolveEasedTurn(3.0, Lmax));
  EXPECT_THROW(SolveEasedTurn(3.0, Lmax * (1 + 1e-9)), ConfigError);
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    try {
      SolveEasedTurn(3.0, bad);
      FAIL() << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "easement_length");
    }
  }
  SeabedScanParams p = EasedScan(4.0);
  EXPECT_THROW(MakeSeabedScan(p), ConfigError);
  p.easement_length = 4.0;
  p.junctions = Junctions::kArc;  // the easement length is not used with semicircles
  EXPECT_NO_THROW(MakeSeabedScan(p));
}

TEST(EasedScan, RailsLengthSpacingAndDuration) {
  const auto scan = MakeSeabedScan(EasedScan());
  const Path& path = scan->path();
  const EasedTurn t = SolveEasedTurn(3.0, 1.0);
  // rail, easement, arc, easement, rail, easement, arc, easement, rail
  ASSERT_EQ(path.segments().size(), 9u);
  const double rail_y[] = {0.0, 3.0, 6.0}, rail_heading[] = {0.0, kPi, 0.0};
  for (int r = 0; r < 3; ++r) {
    const PathSegment& seg = path.segments()[static_cast<size_t>(4 * r)];
    EXPECT_FALSE(seg.Turns());
    EXPECT_EQ(seg.length, 10.0);
    const PathPoint a = Path::SegmentPoint(seg, 0.0, 0), b = Path::SegmentPoint(seg, 10.0, 0);
    const double x0 = r == 1 ? 10.0 : 0.0;
    EXPECT_LT((a.position - Vector2(x0, rail_y[r])).norm(), 1e-12) << "rail " << r;
    EXPECT_LT((b.position - Vector2(10.0 - x0, rail_y[r])).norm(), 1e-12) << "rail " << r;
    EXPECT_NEAR(a.heading, rail_heading[r], 1e-14);
  }
  EXPECT_NEAR(path.length(), 30.0 + 2.0 * t.length, 1e-12);
  EXPECT_NEAR(scan->duration(), (30.0 + 2.0 * t.length) / 0.25, 1e-10);
  EXPECT_NEAR(scan->duration(), 165.30, 0.005);  // 157.70 s with semicircles
  // Speed kept: |p_dot| = U everywhere.
  for (double tt = 0.0; tt < scan->duration(); tt += 0.37) {
    EXPECT_NEAR(scan->Evaluate(tt).eta_dot.head<2>().norm(), 0.25, 1e-14) << tt;
  }
  // The apex of the first turn: heading pi/2, at x = 10 + the turn's along-track reach, y = 1.5.
  const Reference apex = scan->Evaluate((10.0 + 0.5 * t.length) / 0.25);
  EXPECT_NEAR(apex.eta(5), kPi / 2, 1e-12);
  EXPECT_NEAR(apex.eta(1), 1.5, 1e-12);
  // Peak curvature in the middle arc.
  EXPECT_NEAR(apex.eta_dot(5), 0.25 / t.equivalent_radius, 1e-14);
}

TEST(EasedScan, ContinuousAcrossEveryJunction) {
  for (const bool starboard : {true, false}) {
    SeabedScanParams p = EasedScan();
    p.first_turn_starboard = starboard;
    p.heading = 0.4;
    const auto scan = MakeSeabedScan(p);
    const auto& segs = scan->path().segments();
    for (size_t i = 0; i + 1 < segs.size(); ++i) {
      // Both sides of the junction, each from its own segment's formulas.
      const PathPoint a = Path::SegmentPoint(segs[i], segs[i].length, 0);
      const PathPoint b = Path::SegmentPoint(segs[i + 1], 0.0, 0);
      EXPECT_LT((a.position - b.position).norm(), 1e-12) << "junction " << i;
      EXPECT_NEAR(a.heading, b.heading, 1e-14) << "junction " << i;
      EXPECT_NEAR(a.curvature, b.curvature, 1e-15) << "junction " << i;
      EXPECT_NEAR(a.curvature_rate, b.curvature_rate, 1e-15) << "junction " << i;
    }
    // The reference in time on both sides of each junction, 1 us apart: eta, eta_dot and
    // eta_ddot (yaw, yaw rate, yaw acceleration) all change by O(1e-6 x their rate) at most.
    const double dt = 1e-6;
    for (size_t i = 1; i < segs.size(); ++i) {
      const double tj = segs[i].s_begin / 0.25;
      const Reference a = scan->Evaluate(tj - dt), b = scan->Evaluate(tj + dt);
      EXPECT_LT((b.eta - a.eta).norm(), 1e-6) << "t = " << tj;
      EXPECT_LT((b.eta_dot - a.eta_dot).norm(), 1e-7) << "t = " << tj;
      EXPECT_LT((b.eta_ddot - a.eta_ddot).norm(), 1e-7) << "t = " << tj;
    }
  }
}

TEST(EasedScan, DerivativesMatchCentralDifferencesEverywhere) {
  // h = 1e-4 s: truncation h^2 |eta'''| / 6 < 1e-9, round-off eps |eta| / h ~ 1e-11, where eta_d
  // is smooth. eta_d is C2 at the junctions (with semicircles eta_ddot jumps there: an O(U / (R
  // h)) difference) but its third derivative psi''' = kappa'' U^3 jumps, by kappa pi^2 U^3 /
  // (2 L_t^2) (kappa'' of the sin^2 easement at its ends): a difference straddling a junction is
  // off by up to h / 4 times that jump. No sample is skipped.
  for (const double Lt : {1.0, 3.0}) {
    SeabedScanParams p = EasedScan(Lt);
    p.ramp_time = Lt == 3.0 ? 10.0 : 0.0;
    const auto scan = MakeSeabedScan(p);
    const double U = 0.25, h = 1e-4;
    const double jump3 =
        SolveEasedTurn(3.0, Lt).peak_curvature * kPi * kPi * U * U * U / (2.0 * Lt * Lt);
    const double tol = 1e-8 + 0.25 * h * jump3;
    const int n = 4000;
    for (int k = 1; k < n; ++k) {
      const double t = scan->duration() * k / n;
      const Reference r = scan->Evaluate(t), rp = scan->Evaluate(t + h), rm = scan->Evaluate(t - h);
      EXPECT_LT(((rp.eta - rm.eta) / (2 * h) - r.eta_dot).norm(), 1e-8) << "t = " << t;
      EXPECT_LT(((rp.eta_dot - rm.eta_dot) / (2 * h) - r.eta_ddot).norm(), tol) << "t = " << t;
    }
    // Centred on each junction.
    for (const PathSegment& seg : scan->path().segments()) {
      if (seg.s_begin == 0.0) continue;
      const double tj = seg.s_begin / U + 0.5 * p.ramp_time;  // at constant speed
      const Reference r = scan->Evaluate(tj), rp = scan->Evaluate(tj + h),
                      rm = scan->Evaluate(tj - h);
      EXPECT_LT(((rp.eta - rm.eta) / (2 * h) - r.eta_dot).norm(), 1e-8) << "t = " << tj;
      EXPECT_LT(((rp.eta_dot - rm.eta_dot) / (2 * h) - r.eta_ddot).norm(), tol) << "t = " << tj;
    }
  }
}

TEST(EasedScan, SemicirclesJumpWhereEasementsDoNot) {
  // The same check on the default turns fails: the yaw rate jumps by U / R at a junction.
  const auto arc = MakeSeabedScan(SeabedScanParams{});
  const double tj = 10.0 / 0.25, dt = 1e-6;
  EXPECT_NEAR(arc->Evaluate(tj + dt).eta_dot(5) - arc->Evaluate(tj - dt).eta_dot(5), 0.25 / 1.5,
              1e-9);
  const auto eased = MakeSeabedScan(EasedScan());
  EXPECT_LT(std::abs(eased->Evaluate(tj + dt).eta_dot(5) - eased->Evaluate(tj - dt).eta_dot(5)),
            1e-9);
  // Peak yaw acceleration U^2 pi / (2 R L_t) in the middle of the entry easement.
  const EasedTurn t = SolveEasedTurn(3.0, 1.0);
  EXPECT_NEAR(eased->Evaluate(tj + 0.5 / 0.25).eta_ddot(5),
              0.25 * 0.25 * kPi / (2.0 * t.equivalent_radius * 1.0), 1e-14);
}

TEST(EasedScan, ProjectionOntoEasements) {
  const auto scan = MakeSeabedScan(EasedScan());
  const Path& path = scan->path();
  const auto& segs = path.segments();
  for (size_t i : {1u, 3u, 5u, 7u}) {  // the four easements
    ASSERT_TRUE(segs[i].easement);
    for (double f : {0.05, 0.3, 0.5, 0.8, 0.97}) {
      const double s = segs[i].s_begin + f * segs[i].length;
      const PathPoint pp = path.At(s);
      const Vector2 n(-pp.tangent.y(), pp.tangent.x());  // starboard normal
      for (double d : {-0.2, -0.01, 0.0, 0.01, 0.2}) {
        const PathProjection pr = path.Project(pp.position + d * n, s - 0.1);
        EXPECT_EQ(pr.segment, static_cast<int>(i));
        EXPECT_NEAR(pr.station, s, 1e-10) << "segment " << i << " f " << f << " d " << d;
        EXPECT_NEAR(pr.cross_track, d, 1e-10);
        EXPECT_NEAR(pr.along_track, 0.0, 1e-10);
        EXPECT_NEAR(pr.heading, pp.heading, 1e-10);
        EXPECT_NEAR(pr.curvature, pp.curvature, 1e-10);
      }
    }
  }
}

}  // namespace
}  // namespace handy
