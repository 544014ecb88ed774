// The thrusters' response to their commands: the closed-form lag against the analytic
// exponential, the rate limit and the dead band exact on constructed inputs, the combined
// response against a fine numerical integration of its ODE, and bad values refused by key.
#include "handy/actuation/thruster_dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "handy/common/error.h"

namespace handy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Thruster WithResponse(double T, double R = kInf, double dead_band = 0.0) {
  Thruster t;
  t.name = "T1";
  t.time_constant = T;
  t.rate_limit = R;
  t.dead_band = dead_band;
  return t;
}

/// Steps one thruster from force F0 with the command u held, n steps of h; F[k] at t = k h.
struct Trace {
  std::vector<double> start, mid, end;
};
Trace StepThruster(const Thruster& t, double h, double F0, double u, int n) {
  const ThrusterDynamics dyn({t}, h);
  ThrustVector F = ThrustVector::Constant(1, F0), cmd = ThrustVector::Constant(1, u);
  ThrustVector F_start, F_mid, F_end;
  Trace tr;
  for (int k = 0; k < n; ++k) {
    dyn.Step(F, cmd, &F_start, &F_mid, &F_end);
    tr.start.push_back(F_start(0));
    tr.mid.push_back(F_mid(0));
    tr.end.push_back(F_end(0));
    F = F_end;
  }
  return tr;
}

TEST(ThrusterDynamics, LagIsTheAnalyticExponentialAtEverySample) {
  const double h = 0.01, u = 10.0, F0 = -2.0;
  // A slow lag (5 steps) and one much faster than the step (0.3 dt).
  for (double T : {5.0 * h, 0.3 * h, 0.25}) {
    SCOPED_TRACE("T = " + std::to_string(T));
    const Trace tr = StepThruster(WithResponse(T), h, F0, u, 400);
    for (int k = 0; k < 400; ++k) {
      const double t = k * h;
      const auto exact = [&](double s) { return u + (F0 - u) * std::exp(-s / T); };
      EXPECT_NEAR(tr.start[k], exact(t), 1e-12) << "k = " << k;
      EXPECT_NEAR(tr.mid[k], exact(t + 0.5 * h), 1e-12) << "k = " << k;
      EXPECT_NEAR(tr.end[k], exact(t + h), 1e-12) << "k = " << k;
    }
    EXPECT_EQ(tr.start[0], F0);  // continuous: a lag does not jump
  }
  // The closed form itself, at arbitrary times.
  for (double s : {0.0, 1e-4, 0.0123, 0.5, 3.0}) {
    EXPECT_NEAR(ThrusterResponse(F0, u, 0.07, kInf, s), u + (F0 - u) * std::exp(-s / 0.07), 1e-12);
  }
}

TEST(ThrusterDynamics, InstantThrusterGivesItsCommandAtOnce) {
  const Trace tr = StepThruster(WithResponse(0.0), 0.01, 3.0, -4.5, 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(tr.start[k], -4.5);
    EXPECT_EQ(tr.mid[k], -4.5);
    EXPECT_EQ(tr.end[k], -4.5);
  }
  const ThrusterDynamics dyn({WithResponse(0.0)}, 0.01);
  EXPECT_FALSE(dyn.active());
  EXPECT_TRUE(ThrusterDynamics({WithResponse(0.1)}, 0.01).active());
}

TEST(ThrusterDynamics, RateLimitIsExactOnConstructedInputs) {
  // h = 2^-6 s and R = 32 N/s: R h = 0.5 N exactly, every partial sum exact.
  const double h = 0.015625, R = 32.0;
  const Trace up = StepThruster(WithResponse(0.0, R), h, 0.0, 10.0, 30);
  for (int k = 0; k < 30; ++k) {
    EXPECT_EQ(up.start[k], std::min(10.0, 0.5 * k)) << k;
    EXPECT_EQ(up.mid[k], std::min(10.0, 0.5 * k + 0.25)) << k;
    EXPECT_EQ(up.end[k], std::min(10.0, 0.5 * (k + 1))) << k;
  }
  const Trace down =
      StepThruster(WithResponse(0.0, R), h, 1.0, -1.75, 8);  // reaches -1.75 mid-step
  const double expected_end[8] = {0.5, 0.0, -0.5, -1.0, -1.5, -1.75, -1.75, -1.75};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(down.end[k], expected_end[k]) << k;
}

TEST(ThrusterDynamics, LagWithRateLimitIsLinearThenExponential) {
  // T = 0.1 s, R = 20 N/s, 0 -> 10 N: rate-limited until |u - F| = R T = 2 N, at
  // s1 = (10 - 2) / 20 = 0.4 s, then 10 - 2 exp(-(s - 0.4) / T).
  const double T = 0.1, R = 20.0, u = 10.0;
  EXPECT_DOUBLE_EQ(ThrusterResponse(0.0, u, T, R, 0.2), 4.0);
  EXPECT_DOUBLE_EQ(ThrusterResponse(0.0, u, T, R, 0.4), 8.0);
  for (double s : {0.45, 0.6, 1.0}) {
    EXPECT_NEAR(ThrusterResponse(0.0, u, T, R, s), u - 2.0 * std::exp(-(s - 0.4) / T), 1e-14);
  }
  // Against RK4 on F_dot = clamp((u - F) / T, -R, R) with a fine step, both directions and a
  // start inside the band (no rate-limited phase).
  for (const double F0 : {0.0, 25.0, 9.0}) {
    double F = F0;
    const double dt = 1e-5;
    const auto f = [&](double x) { return std::clamp((u - x) / T, -R, R); };
    for (int k = 1; k <= 80000; ++k) {
      const double k1 = f(F), k2 = f(F + 0.5 * dt * k1), k3 = f(F + 0.5 * dt * k2),
                   k4 = f(F + dt * k3);
      F += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      if (k % 4000 == 0) {
        EXPECT_NEAR(ThrusterResponse(F0, u, T, R, k * dt), F, 1e-9)
            << "F0 " << F0 << " s " << k * dt;
      }
    }
  }
}

TEST(ThrusterDynamics, DeadBandAndLimitsShapeTheTarget) {
  Thruster t = WithResponse(0.0, kInf, 0.5);
  t.min_force = -2.0;
  t.max_force = 3.0;
  const ThrusterDynamics dyn({t}, 0.01);
  EXPECT_TRUE(dyn.active());
  EXPECT_EQ(dyn.Target(0, 0.4), 0.0);
  EXPECT_EQ(dyn.Target(0, -0.49), 0.0);
  EXPECT_EQ(dyn.Target(0, 0.0), 0.0);
  EXPECT_EQ(dyn.Target(0, 0.5), 0.5);  // |u| below the band gives 0; at the band it passes
  EXPECT_EQ(dyn.Target(0, -0.7), -0.7);
  EXPECT_EQ(dyn.Target(0, 2.9), 2.9);
  EXPECT_EQ(dyn.Target(0, 7.0), 3.0);
  EXPECT_EQ(dyn.Target(0, -9.0), -2.0);
  const Trace tr = StepThruster(t, 0.01, 1.0, 0.3, 2);  // inside the band: no force, at once
  EXPECT_EQ(tr.start[0], 0.0);
  EXPECT_EQ(tr.end[1], 0.0);
}

TEST(ThrusterDynamics, BadValuesAreRefusedByKey) {
  const auto expect_key = [](const Thruster& t, const std::string& key) {
    try {
      ThrusterDynamics dyn({Thruster{}, t}, 0.01);
      ADD_FAILURE() << key << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key);
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_key(WithResponse(-0.1), "thrusters[1] (T1).time_constant");
  expect_key(WithResponse(nan), "thrusters[1] (T1).time_constant");
  expect_key(WithResponse(kInf), "thrusters[1] (T1).time_constant");
  expect_key(WithResponse(0.1, 0.0), "thrusters[1] (T1).rate_limit");
  expect_key(WithResponse(0.1, -5.0), "thrusters[1] (T1).rate_limit");
  expect_key(WithResponse(0.1, nan), "thrusters[1] (T1).rate_limit");
  expect_key(WithResponse(0.1, kInf, -1.0), "thrusters[1] (T1).dead_band");
  expect_key(WithResponse(0.1, kInf, kInf), "thrusters[1] (T1).dead_band");
  try {
    ThrusterDynamics dyn({WithResponse(0.1)}, 0.0);
    ADD_FAILURE() << "h = 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "simulation.dt");
  }
}

// A value just outside its range is printed in full (fmt's shortest form): std::to_string
// would print -1e-9 as -0.000000, which reads as a valid value.
TEST(ThrusterDynamics, AValueJustOutOfRangeIsPrintedAsItIs) {
  try {
    ThrusterDynamics dyn({WithResponse(-1e-9)}, 0.01);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("got -1e-09"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handy
