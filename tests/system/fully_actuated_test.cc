// With a fully actuated vehicle, H = I and nothing to compensate, the controller (12)+(14)
// makes the tracking error of E obey the linear closed loop (15):
//   e'' + Kp e' + Ki e = 0 per component, e(0) = e0, e'(0) = -Kp e0 (chi(0) = 0),
// as long as the inner loop starts converged (nu(0) = nu_c(0)). The simulated error must follow
// the analytic solution up to the O(dt) of the zero-order hold and the Euler integral.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "handy/control/handy_controller.h"
#include "handy/sim/simulator.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

/// RSM's hull with six thrusters along the body axes: X, Y, Z at the origin and three lever
/// arms of 0.3 m giving K, M, N, so that B is square and invertible.
std::shared_ptr<const VehicleModel> FullyActuatedModel() {
  VehicleParams p = testing::RsmParams();
  p.name = "fully actuated";
  p.thrusters = {{"X", {0, 0, 0}, {1, 0, 0}},   {"Y", {0, 0, 0}, {0, 1, 0}},
                 {"Z", {0, 0, 0}, {0, 0, 1}},   {"K", {0, 0.3, 0}, {0, 0, 1}},
                 {"M", {0, 0, 0.3}, {1, 0, 0}}, {"N", {0.3, 0, 0}, {0, 1, 0}}};
  return std::make_shared<const VehicleModel>(p);
}

/// e(t) of e'' + Kp e' + Ki e = 0, e(0) = e0, e'(0) = -Kp e0 (distinct real roots).
double AnalyticError(double e0, double Kp, double Ki, double t) {
  const double disc = std::sqrt(Kp * Kp - 4.0 * Ki);
  const double s1 = (-Kp + disc) / 2.0, s2 = (-Kp - disc) / 2.0;
  const double A = e0 * (-Kp - s2) / (s1 - s2), B = e0 - A;
  return A * std::exp(s1 * t) + B * std::exp(s2 * t);
}

struct Deviation {
  double max_dev = 0.0;    // max over t, DOF of |e_sim - e_analytic|
  double final_err = 0.0;  // max |e| at the end
};

Deviation RunFullyActuated(double dt) {
  const auto model = FullyActuatedModel();
  HandyControllerParams params;
  params.task = DofMask::Ones();
  params.freed_rotations = DofMask::Zero();
  HandyController controller(model, params);
  EXPECT_EQ(controller.solution().H, Matrix6::Identity());
  EXPECT_EQ(controller.solution().h_E, DofMask::Ones());

  const auto traj = MakeStraightLine(StraightLineParams{});
  Vector6 e0;
  e0 << 0.3, -0.2, 0.1, 0.0, 0.0, 0.2;
  const Reference ref0 = traj->Evaluate(0.0);
  const Vector6 eta_E0 = ref0.eta - e0;
  SimulationConfig sc;
  sc.dt = dt;
  sc.duration = 20.0;
  sc.eta0 = BodyPoseFromTrackingPoint(eta_E0.head<3>(), eta_E0.tail<3>(), params.tracking_point);
  GuidanceOutput g;
  controller.guidance().Evaluate(ref0, sc.eta0, Vector6::Zero(), Vector6::Zero(), &g);
  sc.nu0 = g.nu_c;  // the inner loop starts converged

  Simulator sim(*model, controller, *traj, sc);
  std::vector<Sample> log;
  log.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  EXPECT_EQ(sim.Run(&log), SimulationStatus::kFinished) << sim.message();
  Deviation d;
  for (const Sample& s : log) {
    for (int i = 0; i < 6; ++i) {
      const double expected = AnalyticError(e0(i), params.Kp(i), params.Ki(i), s.t);
      d.max_dev = std::max(d.max_dev, std::abs(s.error(i) - expected));
    }
  }
  d.final_err = log.back().error.cwiseAbs().maxCoeff();
  return d;
}

TEST(FullyActuated, TrackingErrorFollowsTheLinearClosedLoop) {
  const Deviation d1 = RunFullyActuated(0.01);
  const Deviation d2 = RunFullyActuated(0.005);
  std::printf(
      "max |e - e_analytic| over 20 s: %.3e (dt 0.01), %.3e (dt 0.005), ratio %.2f; "
      "final |e| %.2e\n",
      d1.max_dev, d2.max_dev, d1.max_dev / d2.max_dev, d1.final_err);
  // The zero-order hold and the Euler integral are first order in dt. Size: at the start nu_c
  // changes at about Kp^2 |e0| (e' = -Kp e0, decaying at rate Kp), the held control lags it by
  // about dt/2, for about 1/Kp: a position deviation of about dt Kp |e0| / 2 = 0.012 m at
  // dt = 0.01. Bound it by twice that, and check that it halves with dt.
  EXPECT_LT(d1.max_dev, 0.01 * 8.0 * 0.3);
  EXPECT_GT(d1.max_dev / d2.max_dev, 1.6);
  EXPECT_LT(d1.max_dev / d2.max_dev, 2.4);
  // e'(0) = -Kp e0 puts almost all of e0 on the fast root s2 = -4 - sqrt(14); the slow root
  // s1 = -0.258 1/s carries -0.0345 e0, so after 20 s |e| ~ 0.3 * 0.0345 * e^(-5.17) = 6e-5 m.
  EXPECT_LT(d1.final_err, 1e-3);
}

}  // namespace
}  // namespace handy
