// The RK4 step (Fossen 2021 appendix B): exact on polynomials of degree 4 in time, fourth
// order on the smooth open-loop vehicle model, and the closed loop with a held control is
// first order (the zero-order hold, not RK4, limits it).
#include "handy/sim/rk4.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "handy/model/vehicle_model.h"
#include "handy/sim/plant_step.h"
#include "testing/fixtures.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

TEST(Rk4, ExactOnAQuarticInTime) {
  // x' = 4 t^3 + 3 t^2 - 1 has x(t) = t^4 + t^3 - t: Simpson's rule, which RK4 reduces to when
  // f depends on t only, is exact for cubics.
  const auto f = [](double t, const double&) { return 4.0 * t * t * t + 3.0 * t * t - 1.0; };
  double x = 0.0;
  const double h = 0.25;
  for (int k = 0; k < 12; ++k) x = Rk4Step(f, k * h, x, h);
  const double T = 3.0;
  EXPECT_NEAR(x, T * T * T * T + T * T * T - T, 1e-12);
}

TEST(Rk4, OneStepMatchesTheTaylorSeriesToFourthOrder) {
  // x' = x: one step gives 1 + h + h^2/2 + h^3/6 + h^4/24 exactly.
  const auto f = [](double, const double& x) { return x; };
  for (double h : {0.1, 0.5, 1.0}) {
    EXPECT_NEAR(Rk4Step(f, 0.0, 1.0, h), 1 + h + h * h / 2 + h * h * h / 6 + h * h * h * h / 24,
                1e-15);
  }
}

/// A smooth time-varying input: surge, heave, roll and yaw forces of a few newtons.
Vector6 SmoothInput(double t) {
  Vector6 tau;
  tau << 6.0 + 2.0 * std::sin(0.8 * t), 0.0, 1.5 * std::cos(0.5 * t), 0.3 * std::sin(1.1 * t), 0.0,
      0.4 * std::cos(0.7 * t);
  return tau;
}

Vector12 OpenLoop(const VehicleModel& model, double dt, double T) {
  Vector12 x;
  x << 0.0, 0.0, 2.0, 0.1, 0.05, 0.2, 0.3, 0.05, 0.02, 0.1, 0.05, 0.1;
  const auto f = [&](double t, const Vector12& s) {
    return model.StateDerivative(s, SmoothInput(t), Vector3::Zero());
  };
  const long n = std::lround(T / dt);
  for (long k = 0; k < n; ++k) x = Rk4Step(f, static_cast<double>(k) * dt, x, dt);
  return x;
}

struct OrderRatios {
  double coarse, fine;  // e(dt)/e(dt/2) for dt = 0.1 and dt = 0.05
};

OrderRatios MeasureOrder(const VehicleModel& model, const char* name) {
  const double T = 8.0, dt = 0.1;
  const Vector12 ref = OpenLoop(model, dt / 64.0, T);
  const double e1 = (OpenLoop(model, dt, T) - ref).norm();
  const double e2 = (OpenLoop(model, dt / 2.0, T) - ref).norm();
  const double e4 = (OpenLoop(model, dt / 4.0, T) - ref).norm();
  std::printf(
      "%s: global error at T = 8 s: %.3e (dt 0.1) %.3e (0.05) %.3e (0.025); "
      "ratios %.2f %.2f\n",
      name, e1, e2, e4, e1 / e2, e2 / e4);
  return {e1 / e2, e2 / e4};
}

TEST(Rk4, FourthOrderOnTheOpenLoopVehicle) {
  // RSM with linear damping of similar size: every term of eq. (7) is then smooth, as RK4's
  // fourth order assumes: the error falls by 2^4 = 16 per halving of dt.
  VehicleParams smooth = testing::RsmParams();
  smooth.linear_damping = smooth.quadratic_damping * 0.3;
  smooth.quadratic_damping.setZero();
  const OrderRatios s = MeasureOrder(VehicleModel(smooth), "RSM, linear damping");
  EXPECT_GT(s.coarse, 13.0);
  EXPECT_LT(s.coarse, 19.0);
  EXPECT_GT(s.fine, 13.0);
  EXPECT_LT(s.fine, 19.0);
  // RSM itself: Table 1's quadratic damping u|u| is only C1 where a velocity crosses zero,
  // which adds a third-order share that grows in relative terms as dt shrinks (measured
  // ratios 16.6 then 13.3). Fourth order at the coarse pair, at least third at the fine one.
  const OrderRatios r = MeasureOrder(*testing::RsmModel(), "RSM");
  EXPECT_GT(r.coarse, 13.0);
  EXPECT_LT(r.coarse, 19.0);
  EXPECT_GT(r.fine, 8.0);
  EXPECT_LT(r.fine, 19.0);
}

TEST(Rk4, ClosedLoopWithHeldControlIsFirstOrder) {
  // The paper task for 5 s with H_p: the control is held over each step, so halving dt
  // halves the error (not 16 x).
  const auto model = testing::RsmModel();
  const auto traj = testing::PaperScan();
  const auto params = testing::PaperControllerParams(testing::RollCompensation());
  const auto final_state = [&](double dt) {
    SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.1, 2.0), dt);  // 0.1 m off
    sc.duration = 5.0;
    HandyController controller(model, params);
    Simulator sim(*model, controller, *traj, sc);
    EXPECT_EQ(sim.Run(nullptr), SimulationStatus::kFinished) << sim.message();
    return Vector12(sim.state());
  };
  const Vector12 ref = final_state(0.01 / 64.0);
  const double e1 = (final_state(0.02) - ref).norm(), e2 = (final_state(0.01) - ref).norm();
  std::printf("closed loop: error at 5 s %.3e (dt 0.02) %.3e (dt 0.01), ratio %.2f\n", e1, e2,
              e1 / e2);
  EXPECT_GT(e1 / e2, 1.5);
  EXPECT_LT(e1 / e2, 3.0);
}

}  // namespace
}  // namespace handy
