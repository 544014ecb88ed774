// The SMC baseline's surfaces (baselines.md section 2.3): errors of E in the reference's heading
// frame with their signs and the ±pi wrap, sigma_dot = F + G tau_a checked against a central
// difference along the true model's motion, the yaw-surface pole placement, bad input, and on
// the target the control holds the state exactly in the model.
#include <gtest/gtest.h>

#include <cmath>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/control/los_controller.h"  // kBaselineActuated
#include "handy/control/sliding_mode_controller.h"
#include "handy/kinematics/kinematics.h"
#include "handy/sim/rk4.h"
#include "handy/sim/simulator.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::kPaperE;
using testing::PaperScan;
using testing::RsmModel;

ControlInput InputAt(const PathTrajectory& traj, double t, const Vector3& offset_ned,
                     double yaw_offset) {
  ControlInput in;
  in.t = t;
  in.ref = traj.Evaluate(t);
  const Vector3 p_E = in.ref.eta.head<3>() + offset_ned;
  in.eta = BodyPoseFromTrackingPoint(p_E, Vector3(0, 0, in.ref.eta(5) + yaw_offset), kPaperE);
  in.nu << 0.25, 0, 0, 0, 0, 0;
  return in;
}

/// RSM with every thruster limited to +-`limit` N (Table 1 gives none).
std::shared_ptr<const VehicleModel> LimitedRsm(double limit) {
  VehicleParams p = testing::RsmParams();
  for (Thruster& t : p.thrusters) {
    t.min_force = -limit;
    t.max_force = limit;
  }
  return std::make_shared<const VehicleModel>(p);
}

TEST(SmcSurfaces, ErrorsOfEInTheReferenceFrameWithSigns) {
  const auto traj = PaperScan();
  SlidingModeController smc(RsmModel(), SmcParams{});
  const double t_rail2 = (traj->path().segments()[2].s_begin + 5.0) / 0.25;  // heading pi
  for (const double side : {-1.0, 1.0}) {
    // Heading pi (south), starboard is west, i.e. -y in NED.
    const ControlInput in = InputAt(*traj, t_rail2, Vector3(0.0, -0.1 * side, 0.05), 0.0);
    SmcSurfaces s;
    smc.Surfaces(in, Eigen::Vector4d::Zero(), &s);
    EXPECT_NEAR(s.e.y(), 0.1 * side, 1e-12);  // starboard positive
    EXPECT_NEAR(s.e.x(), 0.0, 1e-12);
    EXPECT_NEAR(s.e.z(), 0.05, 1e-12);  // too deep: positive (e~ = p_E - p_E,d)
    EXPECT_NEAR(s.e_psi, 0.0, 1e-12);
  }
}

TEST(SmcSurfaces, YawWrapsAtPi) {
  const auto traj = PaperScan();
  SlidingModeController smc(RsmModel(), SmcParams{});
  const double t = (traj->path().segments()[2].s_begin + 5.0) / 0.25;
  ControlInput a = InputAt(*traj, t, Vector3(0.0, 0.05, 0.0), 0.02);  // yaw pi + 0.02
  ControlInput b = a;
  b.eta(5) -= 2.0 * kPi;  // the same attitude, wrapped to -pi + 0.02
  SmcSurfaces sa, sb;
  smc.Surfaces(a, Eigen::Vector4d::Zero(), &sa);
  smc.Surfaces(b, Eigen::Vector4d::Zero(), &sb);
  EXPECT_NEAR(sa.e_psi, 0.02, 1e-12);
  EXPECT_NEAR(sb.e_psi, 0.02, 1e-12);
  EXPECT_LT((sa.sigma - sb.sigma).norm(), 1e-12);
  ControlOutput ua, ub;
  SlidingModeController smc_b(RsmModel(), SmcParams{});
  smc.Step(a, 0.01, &ua);
  smc_b.Step(b, 0.01, &ub);
  EXPECT_LT((ua.u - ub.u).norm(), 1e-9);
}

// sigma_dot = F + G tau_a along the model's motion (no current), by central differences, on a
// rail and in a turn, with a perturbed state and random actuated wrenches.
TEST(SmcSurfaces, SigmaDotIsAffineInTheActuatedWrench) {
  const auto model = RsmModel();
  const auto traj = PaperScan();
  SlidingModeController smc(model, SmcParams{});
  testing::Rng rng(7);
  const double kH = 1e-4;
  for (const double t : {20.0, 45.0, 50.0, 80.0}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vector3 offset = rng.Vec3(-0.1, 0.1);
      const double roll = rng.Uniform(-0.2, 0.2);
      ControlInput in = InputAt(*traj, t, offset, roll);
      in.eta(3) = rng.Uniform(-0.2, 0.2);
      in.eta(4) = rng.Uniform(-0.2, 0.2);
      in.nu << 0.25 + rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05),
          rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1);
      const Eigen::Vector4d I{rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1),
                              rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1)};
      const Eigen::Vector4d tau_a{rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-1, 1),
                                  rng.Uniform(-1, 1)};
      Vector6 tau = Vector6::Zero();
      tau(0) = tau_a(0), tau(2) = tau_a(1), tau(3) = tau_a(2), tau(5) = tau_a(3);
      SmcSurfaces s0;
      smc.Surfaces(in, I, &s0);
      const Eigen::Vector4d I_rate(s0.e.x(), s0.e.z(), in.eta(3), s0.e.y());
      Vector12 x;
      x << in.eta, in.nu;
      const auto f = [&](double, const Vector12& xx) {
        return model->StateDerivative(xx, tau, Vector3::Zero());
      };
      Eigen::Vector4d sig[2];
      for (int k = 0; k < 2; ++k) {
        const double h = k == 0 ? kH : -kH;
        const Vector12 xh = Rk4Step(f, t, x, h);
        ControlInput ih;
        ih.t = t + h;
        ih.ref = traj->Evaluate(t + h);
        ih.eta = xh.head<6>();
        ih.nu = xh.tail<6>();
        SmcSurfaces sh;
        smc.Surfaces(ih, I + h * I_rate, &sh);
        sig[k] = sh.sigma;
      }
      const Eigen::Vector4d fd = (sig[0] - sig[1]) / (2.0 * kH);
      const Eigen::Vector4d analytic = s0.F + s0.G * tau_a;
      EXPECT_LT((fd - analytic).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + analytic.norm()))
          << "t = " << t << "\nfd " << fd.transpose() << "\nanalytic " << analytic.transpose();
    }
  }
}

TEST(SmcYawSurface, TriplePoleAtMinusOmega) {
  for (const double omega : {0.3, 0.6, 1.0}) {
    for (const double U : {0.25, 0.5}) {
      const double x_E = 0.2, c_v = omega / U;
      const SmcYawSurface y = YawSurfaceByPolePlacement(omega, U, x_E, c_v);
      const double a = 1.0 + c_v * x_E;
      // a s^3 + (c_psi + c_v U + c_y x_E) s^2 + (c_y U + c_I x_E) s + c_I U = a (s + omega)^3
      EXPECT_NEAR(y.c_psi + c_v * U + y.c_y * x_E, 3.0 * a * omega, 1e-12);
      EXPECT_NEAR(y.c_y * U + y.c_I * x_E, 3.0 * a * omega * omega, 1e-12);
      EXPECT_NEAR(y.c_I * U, a * omega * omega * omega, 1e-12);
      EXPECT_GT(y.c_psi, 0.0);
    }
  }
  // The defaults of baselines.md section 2.4 (U = 0.5, omega = 0.3, c_v = 0.6): c_psi = 0.59,
  // c_y = 0.58, c_I = 0.06.
  const SmcYawSurface d = YawSurfaceByPolePlacement(0.3, 0.5, 0.2, 0.6);
  EXPECT_NEAR(d.c_psi, 0.59, 0.01);
  EXPECT_NEAR(d.c_y, 0.58, 0.01);
  EXPECT_NEAR(d.c_I, 0.06, 0.01);
}

TEST(SmcParams, BadInputIsRejectedWithTheKey) {
  // c_v so large that the triple pole needs c_psi < 0.
  try {
    YawSurfaceByPolePlacement(0.625, 0.25, 0.2, 50.0);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "yaw_pole");
  }
  EXPECT_THROW(YawSurfaceByPolePlacement(1.0, 0.25, 0.2, -5.0), ConfigError);  // 1 + c_v x_E < 0
  SmcParams p;
  p.boundary_layer(2) = 0.0;
  try {
    SlidingModeController smc(RsmModel(), p);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "boundary_layer.roll");
  }
  // Without T4 the vertical thrusters cannot make heave and roll independently.
  VehicleParams vp = testing::RsmParams();
  vp.thrusters.pop_back();
  const auto crippled = std::make_shared<const VehicleModel>(vp);
  try {
    SlidingModeController smc(crippled, SmcParams{});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "thrusters");
    EXPECT_EQ(e.subject(), ConfigSubject::kVehicle);
  }
}

TEST(SlidingModeController, HoldsTheStateOnTheTargetExactly) {
  const auto model = RsmModel();
  SlidingModeController smc(model, SmcParams{});
  const ControlInput in = InputAt(*PaperScan(), 10.0, Vector3::Zero(), 0.0);
  ControlOutput out;
  smc.Step(in, 0.01, &out);
  const Vector6 nu_dot = model->Acceleration(in.eta, in.nu, out.tau, Vector3::Zero());
  for (int k : kBaselineActuated) EXPECT_NEAR(nu_dot(k), 0.0, 1e-12) << "DOF " << k;
}

// Anti-windup by conditional integration: with thrusters limited to 4 N and E started 0.3 m to
// starboard the start saturates; the integral state [∫e_x, ∫e_z, ∫phi, ∫e_y] stays exactly
// where it was while it does, and moves while it does not.
TEST(SlidingModeController, IntegralsAreFrozenExactlyWhileSaturated) {
  const auto model = LimitedRsm(4.0);
  SlidingModeController smc(model, SmcParams{});
  const auto scan = PaperScan();
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.3, 2.0));
  sc.duration = 20.0;
  Simulator sim(*model, smc, *scan, sc);
  int saturated = 0, moved = 0;
  Sample s;
  for (long k = 0; k < sim.num_steps(); ++k) {
    const Eigen::Vector4d before = smc.integral_state();
    ASSERT_NE(sim.Step(&s), SimulationStatus::kNonFinite) << sim.message();
    if (s.control.saturated) {
      ++saturated;
      ASSERT_TRUE(smc.integral_state() == before) << "t = " << s.t;
    } else {
      moved += smc.integral_state() != before ? 1 : 0;
    }
  }
  EXPECT_GT(saturated, 20);
  EXPECT_GT(moved, 1000);
}

}  // namespace
}  // namespace handy
