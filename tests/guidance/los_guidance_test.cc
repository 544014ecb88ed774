// Geometry of the LOS baseline: the path projection (cross- and along-track errors on lines and
// arcs, signs on both sides, a rail at heading pi, junctions, the station hint) and the LOS
// guidance laws of baselines.md section 1 evaluated at E.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/guidance/los_guidance.h"
#include "handy/kinematics/kinematics.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::kPaperE;
using testing::PaperScan;

// The paper scan: rail 0 north from (0,0), turn 1 to starboard around (10, 1.5), rail 2 south
// from (10, 3) (heading pi), turn 3 to port around (0, 4.5), rail 4 north from (0, 6).
const Path& ScanPath() {
  static const auto traj = PaperScan();
  return traj->path();
}
constexpr double kR = 1.5;

TEST(PathProjection, LineSignsStarboardPositive) {
  const Path& path = ScanPath();
  const PathProjection right = path.Project(Vector2(3.0, 0.4), 3.0);  // east of a north rail
  EXPECT_EQ(right.segment, 0);
  EXPECT_NEAR(right.station, 3.0, 1e-12);
  EXPECT_NEAR(right.cross_track, 0.4, 1e-12);
  EXPECT_NEAR(right.along_track, 0.0, 1e-12);
  EXPECT_NEAR(right.heading, 0.0, 1e-12);
  const PathProjection left = path.Project(Vector2(3.0, -0.4), 3.0);
  EXPECT_NEAR(left.cross_track, -0.4, 1e-12);
  // Before the start the projection clamps and the offset is along-track.
  const PathProjection before = path.Project(Vector2(-0.5, 0.1), 0.0);
  EXPECT_NEAR(before.station, 0.0, 1e-12);
  EXPECT_NEAR(before.along_track, -0.5, 1e-12);
  EXPECT_NEAR(before.cross_track, 0.1, 1e-12);
}

TEST(PathProjection, RailAtHeadingPi) {
  const Path& path = ScanPath();
  const double s2 = path.segments()[2].s_begin;
  // Rail 2 runs south along y = 3; heading south, starboard is west (smaller y).
  const PathProjection west = path.Project(Vector2(5.0, 2.7), s2 + 5.0);
  EXPECT_EQ(west.segment, 2);
  EXPECT_NEAR(west.station, s2 + 5.0, 1e-9);
  EXPECT_NEAR(west.cross_track, 0.3, 1e-9);
  EXPECT_NEAR(west.heading, kPi, 1e-12);  // unwrapped, as the reference's yaw
  const PathProjection east = path.Project(Vector2(5.0, 3.3), s2 + 5.0);
  EXPECT_NEAR(east.cross_track, -0.3, 1e-9);
}

TEST(PathProjection, ArcsBothTurnDirectionsAndBothSides) {
  const Path& path = ScanPath();
  // Starboard turn: the top of the arc (11.5, 1.5), heading east; the centre (10, 1.5) lies to
  // starboard, so inside the circle is starboard: e = R - |p - c|.
  const double s1 = path.segments()[1].s_begin;
  for (const double rho : {1.2, 1.4, 1.6, 1.9}) {
    const PathProjection p = path.Project(Vector2(10.0 + rho, 1.5), s1 + 1.0);
    EXPECT_EQ(p.segment, 1);
    EXPECT_NEAR(p.cross_track, kR - rho, 1e-12) << rho;
    EXPECT_NEAR(p.along_track, 0.0, 1e-12);
    EXPECT_NEAR(p.station, s1 + 0.5 * kPi * kR, 1e-12);
    EXPECT_NEAR(p.heading, 0.5 * kPi, 1e-12);
    EXPECT_NEAR(p.curvature, 1.0 / kR, 1e-15);
  }
  // Port turn around (0, 4.5): from heading pi the heading decreases; at the southmost point
  // (-1.5, 4.5) the path heads east (pi/2).
  const double s3 = path.segments()[3].s_begin;
  for (const double rho : {1.2, 1.8}) {
    const PathProjection p = path.Project(Vector2(-rho, 4.5), s3 + 2.0);
    EXPECT_EQ(p.segment, 3);
    EXPECT_NEAR(p.heading, 0.5 * kPi, 1e-12);  // heading east at the southmost point
    // Heading east, the centre (north of the point) lies to port: inside is port,
    // e = -(R - |p - c|).
    EXPECT_NEAR(p.cross_track, -(kR - rho), 1e-12) << rho;
    EXPECT_NEAR(p.station, s3 + 0.5 * kPi * kR, 1e-12);
  }
}

TEST(PathProjection, ContinuousAcrossJunctionsAndTheHintPicksTheRail) {
  const Path& path = ScanPath();
  // Walk a parallel offset curve 0.1 m to starboard across every junction: the projection must
  // give back the station and the offset, with the hint lagging by 0.3 m.
  for (double s = 0.5; s < path.length() - 0.5; s += 0.01) {
    const PathPoint pp = path.At(s);
    const Vector2 n(-std::sin(pp.heading), std::cos(pp.heading));
    const PathProjection p = path.Project(pp.position + 0.1 * n, s - 0.3);
    ASSERT_NEAR(p.station, s, 1e-9) << s;
    ASSERT_NEAR(p.cross_track, 0.1, 1e-9) << s;
    ASSERT_NEAR(Ssa(p.heading - pp.heading), 0.0, 1e-9) << s;
  }
  // A point midway between rail 0 and rail 2 belongs to whichever rail the target is on.
  const Vector2 mid(5.0, 1.5);
  const PathProjection on0 = path.Project(mid, 5.0);
  EXPECT_EQ(on0.segment, 0);
  EXPECT_NEAR(on0.cross_track, 1.5, 1e-12);
  const PathProjection on2 = path.Project(mid, path.segments()[2].s_begin + 5.0);
  EXPECT_EQ(on2.segment, 2);
  EXPECT_NEAR(on2.cross_track, 1.5, 1e-9);  // west of a south-going rail: starboard
}

TEST(PathProjection, OpenEndAfterTheLastRail) {
  const Path& path = ScanPath();
  const PathProjection p = path.Project(Vector2(10.4, 6.05), path.length());
  EXPECT_EQ(p.segment, 4);
  EXPECT_NEAR(p.station, path.length() + 0.4, 1e-9);
  EXPECT_NEAR(p.along_track, 0.0, 1e-12);
  EXPECT_NEAR(p.cross_track, 0.05, 1e-9);
}

class LosGuidanceTest : public ::testing::Test {
 protected:
  LosGuidance Make(const LosGuidanceParams& p) const {
    return LosGuidance(std::make_shared<const Path>(ScanPath()), kPaperE, p);
  }
  static LosGuidanceParams Plain() {
    LosGuidanceParams p;
    p.measured_crab = false;
    return p;
  }
  // State that puts E at p_E with yaw psi, level, moving at speed U along the yaw.
  static void State(const Vector3& p_E, double psi, double U, Vector6* eta, Vector6* nu) {
    *eta = BodyPoseFromTrackingPoint(p_E, Vector3(0, 0, psi), kPaperE);
    *nu << U, 0, 0, 0, 0, 0;
  }
  static Reference Target(double s) {
    static const auto traj = PaperScan();
    return traj->Evaluate(s / 0.25);
  }
};

TEST_F(LosGuidanceTest, LookaheadAngleAtTheCrossTrackErrorOfE) {
  const LosGuidanceParams p = Plain();
  const LosGuidance g = Make(p);
  const Reference ref = Target(4.0);
  for (const double e : {-p.lookahead, 0.0, p.lookahead}) {
    Vector6 eta, nu;
    State(Vector3(4.0, e, 2.0), 0.0, 0.25, &eta, &nu);
    LosGuidanceOutput out;
    g.Evaluate(ref, eta, nu, LosGuidanceState{}, &out);
    EXPECT_NEAR(out.cross_track, e, 1e-12);                      // at E, not at the body origin
    EXPECT_NEAR(out.psi_d, std::atan(-e / p.lookahead), 1e-12);  // ±45 deg at e = ±Delta
  }
}

TEST_F(LosGuidanceTest, SpeedLawClosesTheLeadExactly) {
  const LosGuidanceParams p = Plain();
  const LosGuidance g = Make(p);
  const Reference ref = Target(4.0);
  for (const double lead : {-0.3, -0.05, 0.0, 0.05, 0.3}) {
    for (const double e : {0.0, 0.1}) {
      Vector6 eta, nu;
      State(Vector3(4.0 + lead, e, 2.0), 0.0, 0.25, &eta, &nu);
      LosGuidanceOutput out;
      g.Evaluate(ref, eta, nu, LosGuidanceState{}, &out);
      EXPECT_NEAR(out.along_track_lead, lead, 1e-12);
      // ds_t/dt = U_d cos(chi_r) - U_t = -kappa_s s_t / sqrt(s_t^2 + Delta_s^2)  (section 1.3)
      const double chi_r = std::atan(-e / p.lookahead);
      const double closing = out.speed_d * std::cos(chi_r) - 0.25;
      EXPECT_NEAR(closing, -p.speed_gain * lead / std::hypot(lead, p.speed_lookahead), 1e-12);
    }
  }
}

TEST_F(LosGuidanceTest, ArcLengthLeadOnATurnAndRateFeedForward) {
  const LosGuidance g = Make(Plain());
  const double s1 = ScanPath().segments()[1].s_begin;
  // E on the circle a quarter turn in, moving tangentially at U; the target 0.2 m behind.
  const PathPoint pp = ScanPath().At(s1 + 0.25 * kPi * kR);
  Vector6 eta, nu;
  State(Vector3(pp.position.x(), pp.position.y(), 2.0), pp.heading, 0.25, &eta, &nu);
  // With yaw rate U/R the body moves on the circle only if E does: use r = U/R and the
  // velocity that makes E's velocity tangent: v_E = v + x_E r = 0.
  nu(5) = 0.25 / kR;
  nu(1) = -kPaperE.x() * nu(5);
  LosGuidanceOutput out;
  g.Evaluate(Target(s1 + 0.25 * kPi * kR - 0.2), eta, nu, LosGuidanceState{}, &out);
  EXPECT_NEAR(out.cross_track, 0.0, 1e-9);
  EXPECT_NEAR(out.along_track_lead, 0.2, 1e-9);  // along the arc, not the chord
  EXPECT_NEAR(out.r_d, 0.25 / kR, 1e-9);         // chi_p_dot = kappa * station rate
}

TEST_F(LosGuidanceTest, DepthRateTowardTheTargetDepth) {
  const LosGuidance g = Make(Plain());
  for (const double h : {-0.2, 0.0, 0.2}) {
    Vector6 eta, nu;
    State(Vector3(4.0, 0.0, 2.0 + h), 0.0, 0.25, &eta, &nu);
    LosGuidanceOutput out;
    g.Evaluate(Target(4.0), eta, nu, LosGuidanceState{}, &out);
    EXPECT_NEAR(out.vertical_error, h, 1e-12);
    if (h != 0.0)
      EXPECT_LT(out.z_dot_d * h, 0.0);  // too deep: go up
    else
      EXPECT_NEAR(out.z_dot_d, 0.0, 1e-12);
  }
}

TEST_F(LosGuidanceTest, IntegralAndAdaptiveTermsTurnAgainstAPersistentError) {
  LosGuidanceParams ilos = Plain(), alos = Plain();
  ilos.integral = LosIntegral::kIntegral;
  alos.integral = LosIntegral::kAdaptive;
  Vector6 eta, nu;
  State(Vector3(4.0, 0.05, 2.0), 0.0, 0.25, &eta, &nu);  // E 5 cm to starboard
  LosGuidanceOutput oi, oa;
  Make(ilos).Evaluate(Target(4.0), eta, nu, LosGuidanceState{}, &oi);
  Make(alos).Evaluate(Target(4.0), eta, nu, LosGuidanceState{}, &oa);
  EXPECT_GT(oi.state_dot.y_int, 0.0);
  EXPECT_GT(oa.state_dot.beta_hat, 0.0);
  // A grown integral state steers further to port than plain LOS.
  LosGuidanceState st;
  st.y_int = 1.0;
  st.beta_hat = 0.1;
  LosGuidanceOutput oi2, oa2, plain;
  Make(ilos).Evaluate(Target(4.0), eta, nu, st, &oi2);
  Make(alos).Evaluate(Target(4.0), eta, nu, st, &oa2);
  Make(Plain()).Evaluate(Target(4.0), eta, nu, st, &plain);
  EXPECT_LT(oi2.psi_d, plain.psi_d);
  EXPECT_NEAR(oa2.psi_d, plain.psi_d - 0.1, 1e-12);  // psi = chi_p - beta_hat - atan(e/Delta)
  // ALOS projection: at the bound, an outward update is frozen.
  st.beta_hat = alos.alos_bound;
  Make(alos).Evaluate(Target(4.0), eta, nu, st, &oa2);
  EXPECT_EQ(oa2.state_dot.beta_hat, 0.0);
}

TEST_F(LosGuidanceTest, MeasuredCrabTurnsCourseIntoHeading) {
  LosGuidanceParams p = Plain();
  p.measured_crab = true;
  Vector6 eta, nu;
  State(Vector3(4.0, 0.0, 2.0), 0.0, 0.25, &eta, &nu);
  nu(1) = 0.05;  // E drifts to starboard at 0.05 m/s
  LosGuidanceOutput out;
  Make(p).Evaluate(Target(4.0), eta, nu, LosGuidanceState{}, &out);
  EXPECT_NEAR(out.crab, std::atan2(0.05, 0.25), 1e-12);
  EXPECT_NEAR(out.psi_d, out.course_d - out.crab, 1e-15);
  EXPECT_LT(out.psi_d, 0.0);  // crab to port against the drift
}

// r_d of section 1.5 is the time derivative of the commanded course minus the ALOS estimate,
// chi_d - beta_hat = chi_p + chi_r - beta_hat, along the motion: checked against its central
// difference where the cross-track error and its rate are not zero, on rails and turns, for
// LOS, ILOS (whose chi_r moves with the integral state too) and ALOS (with beta_hat moving).
// The state moves along eta_dot = J(eta) nu, the integral states along their state_dot, the
// target along the reference. With the measured crab off, that is psi_d itself; with it on,
// the crab's own rate is not fed forward, so r_d is the rate of psi_d + crab.
TEST_F(LosGuidanceTest, YawRateCommandIsTheRateOfTheCommandedCourse) {
  testing::Rng rng(41);
  const double kH = 1e-5;
  const auto traj = PaperScan();
  const double s_turn1 = ScanPath().segments()[1].s_begin,
               s_rail2 = ScanPath().segments()[2].s_begin;
  for (const LosIntegral integral :
       {LosIntegral::kNone, LosIntegral::kIntegral, LosIntegral::kAdaptive}) {
    for (const bool crab : {false, true}) {
      LosGuidanceParams p = Plain();
      p.integral = integral;
      p.measured_crab = crab;
      const LosGuidance g = Make(p);
      double largest_rate = 0.0;
      for (const double s : {4.0, s_turn1 + 1.0, s_turn1 + 3.5, s_rail2 + 4.0}) {
        for (int trial = 0; trial < 6; ++trial) {
          SCOPED_TRACE(::testing::Message() << "integral " << static_cast<int>(integral) << " crab "
                                            << crab << " s " << s << " trial " << trial);
          const double t = s / 0.25;
          const PathPoint pp = ScanPath().At(s);
          // E 5-30 cm off the path on either side, yawed off the tangent, moving and turning.
          const double side = trial % 2 ? 1.0 : -1.0;
          const Vector2 n(-std::sin(pp.heading), std::cos(pp.heading));
          const Vector2 p_xy = pp.position + side * rng.Uniform(0.05, 0.3) * n;
          // One draw a statement: the order of a call's arguments is unspecified (g++ and
          // clang++ differ), and the draws must not depend on the compiler.
          const double yaw_off = rng.Uniform(-0.3, 0.3);  // drawn first, as g++ did
          const double depth = 2.0 + rng.Uniform(-0.1, 0.1);
          Vector6 eta, nu;
          State(Vector3(p_xy.x(), p_xy.y(), depth), pp.heading + yaw_off, 0.25, &eta, &nu);
          eta(3) = rng.Uniform(-0.1, 0.1);
          eta(4) = rng.Uniform(-0.1, 0.1);
          nu << rng.Uniform(0.15, 0.35), rng.Uniform(-0.08, 0.08), rng.Uniform(-0.05, 0.05),
              rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), rng.Uniform(-0.2, 0.2);
          LosGuidanceState st;
          st.y_int = rng.Uniform(-1.0, 1.0);
          st.beta_hat = rng.Uniform(-0.2, 0.2);
          st.z_int = rng.Uniform(-0.5, 0.5);
          LosGuidanceOutput out;
          g.Evaluate(traj->Evaluate(t), eta, nu, st, &out);
          ASSERT_GT(std::abs(out.cross_track), 0.04);
          const Vector6 eta_dot = KinematicMatrix(eta) * nu;
          double commanded[2];
          for (int k = 0; k < 2; ++k) {
            const double h = k == 0 ? kH : -kH;
            LosGuidanceState sh = st;
            sh.y_int += h * out.state_dot.y_int;
            sh.beta_hat += h * out.state_dot.beta_hat;
            sh.z_int += h * out.state_dot.z_int;
            LosGuidanceOutput oh;
            g.Evaluate(traj->Evaluate(t + h), eta + h * eta_dot, nu, sh, &oh);
            commanded[k] = oh.psi_d + oh.crab;  // = course_d - beta_hat
          }
          const double fd = (commanded[0] - commanded[1]) / (2.0 * kH);
          EXPECT_NEAR(out.r_d, fd, 1e-6 * (1.0 + std::abs(fd)));
          largest_rate = std::max(largest_rate, std::abs(fd));
        }
      }
      // The rates checked are not small: the cross-track terms dominate them.
      EXPECT_GT(largest_rate, 0.2);
    }
  }
}

TEST(LosGuidanceParams, BadValuesNameTheKey) {
  const auto path = std::make_shared<const Path>(ScanPath());
  LosGuidanceParams p;
  p.lookahead = 0.0;
  try {
    LosGuidance g(path, kPaperE, p);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "lookahead");
  }
  p = LosGuidanceParams{};
  p.min_speed = 0.5;
  EXPECT_THROW(LosGuidance(path, kPaperE, p), ConfigError);
  EXPECT_THROW(LosGuidance(std::make_shared<const Path>(), kPaperE, LosGuidanceParams{}),
               ConfigError);
}

}  // namespace
}  // namespace handy
