// The inner loops of control/inner_loop.h: each correction a(s) against its formula, the
// states' update, and, on a fully actuated toy with a matched disturbance, the bands and
// times that the sampled laws predict:
//   sliding mode: |s_i| enters the boundary layer Phi_i between (|s_i(0)| - Phi_i)/(k_i + D)
//     and (|s_i(0)| - Phi_i)/(k_i - D) (|s_dot| is k_i -+ D outside the layer) and stays in it;
//   super-twisting (fixed gains): s reaches a band c dt^2, c the attractor of the normalised
//     sampled law (computed here from the scalar map), before the time of Moreno and Osorio's
//     (2012) Lyapunov bound, and the band shrinks by 4 when dt halves.
// Bad input names its key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "handy/common/error.h"
#include "handy/control/handy_controller.h"
#include "handy/control/inner_loop.h"
#include "handy/sim/plant_step.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

/// RSM's hull with six thrusters along the body axes, so that B is square and invertible.
std::shared_ptr<const VehicleModel> FullyActuatedModel() {
  VehicleParams p = testing::RsmParams();
  p.name = "fully actuated";
  p.thrusters = {{"X", {0, 0, 0}, {1, 0, 0}},   {"Y", {0, 0, 0}, {0, 1, 0}},
                 {"Z", {0, 0, 0}, {0, 0, 1}},   {"K", {0, 0.3, 0}, {0, 0, 1}},
                 {"M", {0, 0, 0.3}, {1, 0, 0}}, {"N", {0.3, 0, 0}, {0, 1, 0}}};
  return std::make_shared<const VehicleModel>(p);
}

Vector6 V6(double a, double b, double c, double d, double e, double f) {
  return (Vector6() << a, b, c, d, e, f).finished();
}

// ---- the corrections and the state update against their formulas ----------------------

TEST(InnerLoopLaw, FeedbackLinearizingIsEquationTwelve) {
  const Vector6 K = V6(8, 7, 6, 5, 4, 3);
  const InnerLoopLaw law(InnerLoop::kFeedbackLinearizing, K, testing::RsmActuated(), {}, {});
  const Vector6 s = V6(0.1, -0.2, 0.3, -0.4, 0.5, -0.6);
  EXPECT_EQ(law.Correction(s), -K.cwiseProduct(s));
  // And the controller's wrench is eq. (12) bit for bit (the default inner loop).
  const auto model = testing::RsmModel();
  HandyController c(model, testing::PaperControllerParams(testing::RollCompensation()));
  const auto scan = testing::PaperScan();
  ControlInput in;
  in.t = 45.0;
  in.ref = scan->Evaluate(in.t);
  in.eta = V6(10.1, 0.4, 1.8, 0.1, 0.02, 0.6);
  in.nu = V6(0.25, -0.02, 0.01, 0.05, 0.01, 0.16);
  HandyLawOutput out;
  c.Law(in, in.Trig(), &out);
  const Vector6 expected = FeedbackLinearizingWrench(*model, in.eta, in.nu, out.guidance.nu_c,
                                                     out.guidance.nu_c_dot, c.params().K);
  EXPECT_EQ(out.tau_c, expected);
  EXPECT_EQ(out.s, in.nu - out.guidance.nu_c);
}

TEST(InnerLoopLaw, FeedbackLinearizingWrenchIsEquationTwelveWrittenOut) {
  // eq. (12): tau_c = M (nu_c_dot + K (nu_c - nu)) + C(nu) nu + D(nu) nu + g(eta), with the
  // gain term written out component by component, at a state where the velocity error
  // nu_c - nu is of the order of nu itself, so that K (nu_c - nu) dominates the wrench.
  const auto model = testing::RsmModel();
  const Vector6 K = V6(8, 7, 6, 5, 4, 3);
  const Vector6 eta = V6(3.0, -2.0, 5.0, 0.2, -0.15, 1.1);
  const Vector6 nu = V6(0.6, -0.1, 0.05, 0.08, -0.04, 0.2);
  const Vector6 nu_c = V6(1.0, 0.15, -0.1, -0.05, 0.1, -0.2);
  const Vector6 nu_c_dot = V6(0.02, -0.01, 0.03, 0.0, 0.01, -0.02);
  Vector6 gain_term;
  for (int i = 0; i < 6; ++i) gain_term(i) = K(i) * (nu_c(i) - nu(i));
  ASSERT_GT(gain_term.norm(), 50.0 * nu_c_dot.norm());  // the term under test matters
  const Vector6 expected = model->M() * (nu_c_dot + gain_term) + model->Coriolis(nu) +
                           model->Damping(nu) + model->Restoring(eta);
  const Vector6 tau_c = FeedbackLinearizingWrench(*model, eta, nu, nu_c, nu_c_dot, K);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(tau_c(i), expected(i), 1e-12 * (1.0 + std::abs(expected(i)))) << "DOF " << i;
  }
  // What eq. (12) is for (paper, after eq. 12): applied to the model of eq. (7), it leaves the
  // linear closed loop nu_dot = nu_c_dot + K (nu_c - nu), i.e. s_dot = -K s with s = nu - nu_c.
  const Vector6 nu_dot = model->Acceleration(eta, nu, tau_c, Vector3::Zero());
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(nu_dot(i), nu_c_dot(i) + gain_term(i), 1e-10) << "DOF " << i;
  }
}

TEST(InnerLoopLaw, SlidingModeIsTheSaturatedSwitchingTermOnTheActuatedDofs) {
  SlidingModeParams sm;
  sm.gain = V6(1, 2, 3, 4, 5, 6);
  sm.boundary_layer = V6(0.1, 0.1, 0.2, 0.2, 0.3, 0.3);
  const Vector6 K = Vector6::Constant(8.0);
  const InnerLoopLaw law(InnerLoop::kSlidingMode, K, testing::RsmActuated(), sm, {});
  // surge inside the layer (linear, slope k/Phi), heave and yaw outside (+-k), roll on its edge.
  const Vector6 s = V6(0.05, 0.7, -0.5, 0.2, 0.9, 0.31);
  const Vector6 a = law.Correction(s);
  EXPECT_DOUBLE_EQ(a(0), -1.0 * 0.05 / 0.1);
  EXPECT_DOUBLE_EQ(a(2), 3.0);
  EXPECT_DOUBLE_EQ(a(3), -4.0);
  EXPECT_DOUBLE_EQ(a(5), -6.0);
  // Sway and pitch are not actuated on RSM: eq. (12)'s -K s stays there.
  EXPECT_DOUBLE_EQ(a(1), -8.0 * 0.7);
  EXPECT_DOUBLE_EQ(a(4), -8.0 * 0.9);
  // No state.
  InnerLoopLaw moved = law;
  moved.Advance(s, 0.01);
  EXPECT_EQ(moved.Correction(s), a);
}

TEST(InnerLoopLaw, SuperTwistingCorrectionAndAdaptation) {
  SuperTwistingParams st;
  st.alpha = V6(2, 2, 2, 3, 2, 4);
  st.alpha_min = V6(1, 1, 1, 2.9, 1, 1);
  st.alpha_rate = V6(10, 10, 10, 20, 10, 30);
  st.band = Vector6::Constant(0.01);
  st.epsilon = V6(0.5, 0.5, 0.5, 1, 0.5, 2);
  st.lambda = V6(0.1, 0.1, 0.1, 0.2, 0.1, 0.3);
  InnerLoopLaw law(InnerLoop::kSuperTwisting, Vector6::Constant(8.0), testing::RsmActuated(), {},
                   st);
  EXPECT_EQ(law.state().alpha, st.alpha);
  EXPECT_EQ(law.state().w, Vector6::Zero());
  // beta = 2 eps alpha + lambda + 4 eps^2.
  EXPECT_DOUBLE_EQ(law.Beta()(5), 2 * 2 * 4 + 0.3 + 4 * 4);
  const Vector6 s = V6(0.04, 0.5, -0.09, 0.001, 0.2, -0.25);  // roll inside mu
  const Vector6 a = law.Correction(s);
  EXPECT_DOUBLE_EQ(a(0), -2.0 * 0.2);
  EXPECT_DOUBLE_EQ(a(2), 2.0 * 0.3);
  EXPECT_DOUBLE_EQ(a(5), 4.0 * 0.5);
  EXPECT_DOUBLE_EQ(a(1), -8.0 * 0.5);  // not actuated: eq. (12)
  const double dt = 0.01;
  const Vector6 beta = law.Beta();
  law.Advance(s, dt);
  // w_dot = -(beta/2) sign(s), alpha_dot = omega sign(|s| - mu), alpha >= alpha_m.
  EXPECT_DOUBLE_EQ(law.state().w(0), -dt * 0.5 * beta(0));
  EXPECT_DOUBLE_EQ(law.state().w(2), +dt * 0.5 * beta(2));
  EXPECT_DOUBLE_EQ(law.state().w(5), +dt * 0.5 * beta(5));
  EXPECT_DOUBLE_EQ(law.state().alpha(0), 2.0 + dt * 10);
  EXPECT_DOUBLE_EQ(law.state().alpha(3), 2.9);  // 3 - 0.2 falls below alpha_m: held there
  EXPECT_DOUBLE_EQ(law.state().alpha(5), 4.0 + dt * 30);
  EXPECT_EQ(law.state().w(1), 0.0);  // nothing integrates where no thruster acts
  EXPECT_EQ(law.state().alpha(1), 2.0);
  // The next correction uses the new state.
  EXPECT_DOUBLE_EQ(law.Correction(s)(0), -(2.0 + dt * 10) * 0.2 - dt * 0.5 * beta(0));
  law.Reset();
  EXPECT_EQ(law.state().alpha, st.alpha);
  EXPECT_EQ(law.state().w, Vector6::Zero());
}

TEST(InnerLoopLaw, StatesFreezeWhileAThrusterSaturates) {
  VehicleParams p = testing::RsmParams();
  for (auto& t : p.thrusters) {
    t.min_force = -0.2;
    t.max_force = 0.2;
  }
  const auto model = std::make_shared<const VehicleModel>(p);
  HandyControllerParams params = testing::PaperControllerParams(testing::RollCompensation());
  params.inner_loop = InnerLoop::kSuperTwisting;
  HandyController c(model, params);
  const auto scan = testing::PaperScan();
  ControlInput in;
  in.ref = scan->Evaluate(0.0);
  in.eta = testing::PaperStart().eta0;
  in.eta(1) += 0.2;  // off the rail: saturates
  in.nu = testing::PaperStart().nu0;
  ControlOutput out;
  c.Step(in, 0.01, &out);
  ASSERT_TRUE(out.saturated);
  EXPECT_EQ(c.inner_loop().state().w, Vector6::Zero());
  EXPECT_EQ(c.inner_loop().state().alpha, params.super_twisting.alpha);
  EXPECT_EQ(c.integral_state(), Vector6::Zero());
}

// ---- the fully actuated toy ---------------------------------------------------------------

struct ToyRun {
  std::vector<double> t;
  std::vector<Vector6> s;  // nu - nu_c at each sample
};

/// The toy with H = I: E starts on a straight line, nu(0) = nu_c(0) + s0, and the plant gets
/// the matched disturbance M delta(t), delta_i = D sin(omega t + i) (an acceleration, held over
/// each step like the control). RK4 plant, zero-order hold, 20 s.
ToyRun RunToy(const HandyControllerParams& params, double dt, double D, double omega,
              const Vector6& s0, double duration = 20.0) {
  const auto model = FullyActuatedModel();
  HandyController c(model, params);
  const auto line = MakeStraightLine(StraightLineParams{});
  const Reference r0 = line->Evaluate(0.0);
  Vector12 x;
  x.head<6>() =
      BodyPoseFromTrackingPoint(r0.eta.head<3>(), r0.eta.tail<3>(), params.tracking_point);
  GuidanceOutput g;
  c.guidance().Evaluate(r0, x.head<6>(), Vector6::Zero(), Vector6::Zero(), &g);
  x.tail<6>() = g.nu_c + s0;
  ToyRun run;
  const long n = std::lround(duration / dt);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    ControlInput in;
    in.t = t;
    in.eta = x.head<6>();
    in.nu = x.tail<6>();
    in.ref = line->Evaluate(t);
    ControlOutput out;
    c.Step(in, dt, &out);
    run.t.push_back(t);
    run.s.push_back(in.nu - out.nu_c);
    Vector6 delta;
    for (int i = 0; i < 6; ++i) delta(i) = D * std::sin(omega * t + i);
    x = PlantRk4Step(*model, x, out.tau + model->M() * delta, Vector3::Zero(), dt);
  }
  return run;
}

HandyControllerParams ToyParams(InnerLoop kind) {
  HandyControllerParams p;
  p.task = DofMask::Ones();
  p.freed_rotations = DofMask::Zero();
  p.inner_loop = kind;
  return p;
}

const Vector6 kS0 = V6(0.2, -0.15, 0.1, 0.3, -0.25, 0.2);  // [m/s | rad/s]

TEST(InnerLoopToy, SlidingModeEntersItsBoundaryLayerInTheDerivedTimeAndStays) {
  HandyControllerParams p = ToyParams(InnerLoop::kSlidingMode);
  const double k = 1.0, Phi = 0.05, D = 0.5, dt = 0.01;
  p.sliding_mode.gain.setConstant(k);
  p.sliding_mode.boundary_layer.setConstant(Phi);
  const ToyRun run = RunToy(p, dt, D, 1.0, kS0);
  for (int i = 0; i < 6; ++i) {
    // Outside the layer |s| falls at a rate between k - D and k + D.
    const double t_min = (std::abs(kS0(i)) - Phi) / (k + D),
                 t_max = (std::abs(kS0(i)) - Phi) / (k - D);
    double t_in = -1.0, late = 0.0;
    for (size_t j = 0; j < run.t.size(); ++j) {
      const double si = std::abs(run.s[j](i));
      if (t_in < 0.0 && si <= Phi) t_in = run.t[j];
      if (t_in >= 0.0) {
        EXPECT_LE(si, Phi) << "DOF " << i << " left the layer at " << run.t[j];
      }
      if (run.t[j] > 10.0) late = std::max(late, si);
    }
    std::printf("DOF %d: entered the layer at %.2f s (derived %.2f..%.2f s); late |s| %.4f\n", i,
                t_in, t_min, t_max, late);
    EXPECT_GE(t_in, t_min - dt) << i;
    EXPECT_LE(t_in, t_max + dt) << i;
    // Inside, s_dot = -(k/Phi) s + delta settles at |s| <= Phi D / k.
    EXPECT_LE(late, 1.05 * Phi * D / k) << i;
    EXPECT_GE(late, 0.8 * Phi * D / k) << i;
  }
}

/// The attractor of the normalised sampled super-twisting law (Levant 1993: the map is
/// homogeneous, s scales with dt^2 and w with dt): s' = s - alpha sqrt|s| sign(s) + z,
/// z' = z - (beta/2) sign(s) + rho, with rho = dz/dt of the disturbance swept slowly over
/// [-L, L]. Returns c = sup |s| on it, so that the sampled law predicts |s| <= c dt^2.
double SuperTwistingBandConstant(double alpha, double beta, double L) {
  double s = 0.3, z = 0.0, c = 0.0;
  for (int n = 0; n < 400000; ++n) {
    const double rho = L * std::cos(1e-3 * n);
    const double sg = s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
    const double s_next = s - alpha * std::sqrt(std::abs(s)) * sg + z;
    z += -0.5 * beta * sg + rho;
    s = s_next;
    if (n > 100000) c = std::max(c, std::abs(s));
  }
  return c;
}

/// Moreno and Osorio (2012): with zeta = [|s|^(1/2) sign(s), w + delta], A = [[-k1/2, 1/2],
/// [-k2, 0]], k1 = alpha, k2 = beta/2, |d(delta)/dt| <= L, a P > 0 and eps > 0 with
/// [[A'P + PA + eps P + L^2 C'C, PB], [B'P, -1]] <= 0 (C = [1, 0], B = [0; 1]) give
/// V_dot <= -eps lambda_min(P)^(1/2) V^(1/2) for V = zeta' P zeta, so that zeta reaches 0
/// before T = 2 V(0)^(1/2) / (eps lambda_min(P)^(1/2)). Checks the inequality; returns T.
double MorenoOsorioTime(double k1, double k2, double L, const Eigen::Matrix2d& P, double eps,
                        const Eigen::Vector2d& zeta0) {
  Eigen::Matrix2d A;
  A << -k1 / 2, 0.5, -k2, 0.0;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M.topLeftCorner<2, 2>() = A.transpose() * P + P * A + eps * P;
  M(0, 0) += L * L;
  M.topRightCorner<2, 1>() = P.col(1);
  M.bottomLeftCorner<1, 2>() = P.col(1).transpose();
  M(2, 2) = -1.0;
  const double max_eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M).eigenvalues().maxCoeff();
  EXPECT_LE(max_eig, 1e-9) << "the Lyapunov inequality does not hold";
  const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues().minCoeff();
  EXPECT_GT(lmin, 0.0);
  return 2.0 * std::sqrt(zeta0.dot(P * zeta0)) / (eps * std::sqrt(lmin));
}

TEST(InnerLoopToy, SuperTwistingReachesItsOrderDtSquaredBandInTheDerivedTime) {
  const double alpha = 2.0, eps_st = 0.5, D = 0.5, omega = 1.0;
  HandyControllerParams p = ToyParams(InnerLoop::kSuperTwisting);
  p.super_twisting.alpha.setConstant(alpha);
  p.super_twisting.alpha_min.setConstant(alpha);
  p.super_twisting.alpha_rate.setZero();  // fixed gains: the band is the sampled law's
  p.super_twisting.epsilon.setConstant(eps_st);
  p.super_twisting.lambda.setZero();
  const double beta = 2 * eps_st * alpha + 4 * eps_st * eps_st;  // 3
  const double L = D * omega;
  const double c = SuperTwistingBandConstant(alpha, beta, L);
  // A P and eps for k1 = 2, k2 = 1.5, L = 0.5, found offline by minimising the largest T of
  // the six DOFs' starts; MorenoOsorioTime checks the inequality.
  Eigen::Matrix2d P;
  P << 1.3437, -0.4562, -0.4562, 0.4273;
  const double eps_lyap = 0.6403;
  double T = 0.0;
  for (int i = 0; i < 6; ++i) {  // the slowest DOF bounds the time
    const Eigen::Vector2d zeta0(std::sqrt(std::abs(kS0(i))) * (kS0(i) > 0 ? 1 : -1),
                                D * std::sin(static_cast<double>(i)));
    T = std::max(T, MorenoOsorioTime(alpha, beta / 2, L, P, eps_lyap, zeta0));
  }
  double band[2] = {0.0, 0.0}, reached[2] = {0.0, 0.0};
  const double dts[2] = {0.01, 0.005};
  for (int r = 0; r < 2; ++r) {
    const ToyRun run = RunToy(p, dts[r], D, omega, kS0);
    const double limit = 1.25 * c * dts[r] * dts[r];  // 25 %: the hold of the model terms
    for (size_t j = 0; j < run.t.size(); ++j) {
      const double m = run.s[j].cwiseAbs().maxCoeff();
      if (m > limit) reached[r] = run.t[j] + dts[r];
      if (run.t[j] >= T) band[r] = std::max(band[r], m);
    }
  }
  std::printf(
      "band constant c = %.3f; |s| after T = %.2f s: %.3e (dt 0.01, %.2f dt^2), %.3e (dt 0.005, "
      "%.2f dt^2), ratio %.2f; in the band from %.2f s / %.2f s\n",
      c, T, band[0], band[0] / 1e-4, band[1], band[1] / 2.5e-5, band[0] / band[1], reached[0],
      reached[1]);
  EXPECT_LT(T, 10.0);  // the bound is meaningful within the 20 s run
  for (int r = 0; r < 2; ++r) {
    EXPECT_LE(band[r], 1.25 * c * dts[r] * dts[r]);
    EXPECT_LE(reached[r], T);
  }
  EXPECT_GT(band[0] / band[1], 3.0);  // O(dt^2): 4 when dt halves
  EXPECT_LT(band[0] / band[1], 5.0);
  // The band is the super-twisting one, not a linear law's: |s| ~ dt^2, well below a
  // boundary layer, yet the disturbance is 0.5 m/s^2 (a linear K = 8 would leave D/K = 0.06).
  EXPECT_LT(band[0], 1e-3);
}

TEST(InnerLoopToy, SuperTwistingAdaptsItsGainToTheDisturbance) {
  // delta = sin(t + i) m/s^2: |delta_dot| <= L = 1. Fixed gains alpha = 0.3, epsilon = 0.5
  // give beta/2 = 0.65 < L: w cannot follow delta (Levant's condition k2 > L fails) and |s|
  // wanders. Adapting (alpha grows while |s| > mu, so beta = 2 epsilon alpha + 4 epsilon^2
  // with it), |s| stays within a few mu (Shtessel et al.'s real sliding, |s| <= eta_1 > mu).
  HandyControllerParams p = ToyParams(InnerLoop::kSuperTwisting);
  p.super_twisting.alpha.setConstant(0.3);
  p.super_twisting.alpha_min.setConstant(0.3);
  p.super_twisting.epsilon.setConstant(0.5);
  p.super_twisting.band.setConstant(0.002);
  const double D = 1.0, omega = 1.0;
  p.super_twisting.alpha_rate.setZero();
  const ToyRun fixed = RunToy(p, 0.01, D, omega, Vector6::Zero());
  p.super_twisting.alpha_rate.setConstant(20.0);
  const ToyRun adaptive = RunToy(p, 0.01, D, omega, Vector6::Zero());
  double late_fixed = 0.0, late_adaptive = 0.0;
  for (size_t j = 0; j < fixed.t.size(); ++j) {
    if (fixed.t[j] < 10.0) continue;
    late_fixed = std::max(late_fixed, fixed.s[j].cwiseAbs().maxCoeff());
    late_adaptive = std::max(late_adaptive, adaptive.s[j].cwiseAbs().maxCoeff());
  }
  std::printf("late |s|: fixed gains %.4f, adaptive %.4f (mu 0.002)\n", late_fixed, late_adaptive);
  EXPECT_GT(late_fixed, 0.2);
  EXPECT_LT(late_adaptive, 2 * 0.002);
  // Without disturbance, from s = 0, alpha only falls (to alpha_m) and s stays tiny.
  HandyController c(FullyActuatedModel(), p);
  c.inner_loop().set_state({Vector6::Zero(), Vector6::Constant(2.0)});
  const Vector6 s = Vector6::Constant(1e-4);
  for (int k = 0; k < 500; ++k) c.inner_loop().Advance(s, 0.01);
  EXPECT_EQ(c.inner_loop().state().alpha, Vector6::Constant(0.3));
}

// ---- bad input ----------------------------------------------------------------------------

void ExpectKey(InnerLoop kind, const SlidingModeParams& sm, const SuperTwistingParams& st,
               const std::string& key) {
  try {
    InnerLoopLaw law(kind, Vector6::Constant(8.0), testing::RsmActuated(), sm, st);
    ADD_FAILURE() << "no error for " << key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(InnerLoopLaw, BadGainsAndLayersNameTheKey) {
  SlidingModeParams sm;
  sm.boundary_layer(3) = 0.0;
  ExpectKey(InnerLoop::kSlidingMode, sm, {}, "sliding_mode.boundary_layer[3]");
  sm = {};
  sm.gain(0) = -1.0;
  ExpectKey(InnerLoop::kSlidingMode, sm, {}, "sliding_mode.gain[0]");
  sm = {};
  sm.gain(5) = std::nan("");
  ExpectKey(InnerLoop::kSlidingMode, sm, {}, "sliding_mode.gain[5]");
  SuperTwistingParams st;
  st.alpha(2) = 0.0;
  ExpectKey(InnerLoop::kSuperTwisting, {}, st, "super_twisting.alpha[2]");
  st = {};
  st.epsilon(5) = -0.1;
  ExpectKey(InnerLoop::kSuperTwisting, {}, st, "super_twisting.epsilon[5]");
  st = {};
  st.band(0) = 0.0;
  ExpectKey(InnerLoop::kSuperTwisting, {}, st, "super_twisting.band[0]");
  st = {};
  st.alpha_rate(0) = -1.0;
  ExpectKey(InnerLoop::kSuperTwisting, {}, st, "super_twisting.alpha_rate[0]");
  st = {};
  st.alpha_min(3) = 2.0 * st.alpha(3);
  ExpectKey(InnerLoop::kSuperTwisting, {}, st, "super_twisting.alpha[3]");
  // The other kind's parameters are not checked.
  EXPECT_NO_THROW(InnerLoopLaw(InnerLoop::kFeedbackLinearizing, Vector6::Constant(8.0),
                               testing::RsmActuated(), sm, st));
}

TEST(InnerLoopLaw, SamplingCheckRejectsALayerTooThinForTheStep) {
  SlidingModeParams sm;  // defaults: k/Phi = 16 1/s
  EXPECT_NO_THROW(CheckInnerLoopSampling(InnerLoop::kSlidingMode, sm, 0.01));
  EXPECT_NO_THROW(CheckInnerLoopSampling(InnerLoop::kSlidingMode, sm, 1.0 / 16.0));
  try {
    CheckInnerLoopSampling(InnerLoop::kSlidingMode, sm, 0.1);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "sliding_mode.gain[0]");
    EXPECT_NE(e.message().find("1/dt"), std::string::npos) << e.message();
  }
  EXPECT_NO_THROW(CheckInnerLoopSampling(InnerLoop::kSuperTwisting, sm, 0.1));
}

}  // namespace
}  // namespace handy
