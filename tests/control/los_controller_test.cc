// The LOS controller's inner loop and its angle handling: on the target it holds the state
// exactly in the model (the feedback linearisation cancels drag and the 6 N of buoyancy), a rail
// at heading pi gives the same thrust for yaw pi and -pi, the velocity commands have the right
// signs, and a vehicle that does not actuate surge, heave, roll and yaw is rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/control/los_controller.h"
#include "handy/sim/simulator.h"
#include "testing/paper_task.h"

namespace handy {
namespace {

using testing::kPaperE;
using testing::PaperScan;
using testing::RsmModel;

const PathTrajectory& Scan() {
  static const auto traj = PaperScan();
  return *traj;
}

LosController MakeLos(LosParams p = LosParams{}) {
  return LosController(RsmModel(), std::make_shared<const Path>(Scan().path()), p);
}

ControlInput OnTarget(double t, const Vector3& offset_ned = Vector3::Zero(), double yaw = 0.0) {
  ControlInput in;
  in.t = t;
  in.ref = Scan().Evaluate(t);
  in.eta = BodyPoseFromTrackingPoint(in.ref.eta.head<3>() + offset_ned,
                                     Vector3(0, 0, in.ref.eta(5) + yaw), kPaperE);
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

TEST(LosController, HoldsTheStateOnTheTargetExactly) {
  const auto model = RsmModel();
  for (const double t : {10.0, 80.0}) {  // rail 0 (heading 0) and rail 2 (heading pi)
    LosController los = MakeLos();
    const ControlInput in = OnTarget(t);
    ControlOutput out;
    los.Step(in, 0.01, &out);
    const Vector6 nu_dot = model->Acceleration(in.eta, in.nu, out.tau, Vector3::Zero());
    for (int k : kBaselineActuated) EXPECT_NEAR(nu_dot(k), 0.0, 1e-12) << "DOF " << k;
    // The vertical thrusters hold the positive buoyancy (B - W = 6.09 N): about 3 N each.
    EXPECT_NEAR(out.tau(2), model->params().buoyancy - model->params().weight, 1e-9);
    EXPECT_NEAR(out.nu_c(0), 0.25, 1e-12);  // u_d = U on the target
  }
}

TEST(LosController, VelocityCommandsPointBackToThePath) {
  // E 10 cm to starboard of rail 0 and 10 cm deep, 5 cm ahead of the target.
  LosController los = MakeLos();
  ControlOutput out;
  los.Step(OnTarget(10.0, Vector3(0.05, 0.1, 0.1)), 0.01, &out);
  const LosGuidanceOutput& g = los.last_guidance();
  EXPECT_NEAR(g.cross_track, 0.1, 1e-12);
  EXPECT_NEAR(g.along_track_lead, 0.05, 1e-12);
  EXPECT_LT(g.psi_d, 0.0);       // turn to port
  EXPECT_LT(out.nu_c(0), 0.25);  // slow down: E is ahead
  EXPECT_LT(out.nu_c(2), 0.0);   // heave up: E is too deep
  EXPECT_LT(out.tau(5), 0.0);    // yaw moment to port
}

TEST(LosController, RailAtHeadingPiWrapsTheYaw) {
  const double t = 80.0;  // rail 2, reference yaw pi
  ControlInput a = OnTarget(t, Vector3(0.0, 0.05, 0.0), 0.03);
  ControlInput b = a;
  b.eta(5) -= 2.0 * kPi;  // the same attitude, yaw in (-pi, pi]
  LosController la = MakeLos(), lb = MakeLos();
  ControlOutput ua, ub;
  la.Step(a, 0.01, &ua);
  lb.Step(b, 0.01, &ub);
  EXPECT_LT((ua.u - ub.u).norm(), 1e-9);
  EXPECT_GT(std::abs(ua.tau(5)), 1e-3);  // a real yaw command, not a trivial zero
}

TEST(LosController, BadVehicleOrParametersAreRejected) {
  VehicleParams vp = testing::RsmParams();
  vp.thrusters.erase(vp.thrusters.begin());  // no T1: surge and yaw no longer independent
  const auto crippled = std::make_shared<const VehicleModel>(vp);
  try {
    LosController los(crippled, std::make_shared<const Path>(Scan().path()), LosParams{});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "thrusters");
    EXPECT_EQ(e.subject(), ConfigSubject::kVehicle);
  }
  LosParams p;
  p.yaw_damping = -1.0;
  try {
    MakeLos(p);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "yaw_damping");
  }
}

// Anti-windup by conditional integration (baselines.md section 4): with thrusters limited to
// 4 N and E started 0.3 m to starboard the start saturates; the guidance's integral states
// (ILOS's y_int and the vertical z_int) stay exactly where they were while it does, and move
// (by dt times their rates) while it does not.
TEST(LosController, IntegralsAreFrozenExactlyWhileSaturated) {
  const auto model = LimitedRsm(4.0);
  LosParams p;
  p.guidance.integral = LosIntegral::kIntegral;
  LosController los(model, std::make_shared<const Path>(Scan().path()), p);
  SimulationConfig sc = testing::PaperStart(Vector3(0.0, 0.3, 2.0));
  sc.duration = 20.0;
  Simulator sim(*model, los, Scan(), sc);
  int saturated = 0, moved = 0;
  Sample s;
  for (long k = 0; k < sim.num_steps(); ++k) {
    const LosGuidanceState before = los.guidance_state();
    ASSERT_NE(sim.Step(&s), SimulationStatus::kNonFinite) << sim.message();
    const LosGuidanceState after = los.guidance_state();
    const LosGuidanceState& rate = los.last_guidance().state_dot;
    if (s.control.saturated) {
      ++saturated;
      ASSERT_EQ(after.y_int, before.y_int) << "t = " << s.t;
      ASSERT_EQ(after.z_int, before.z_int) << "t = " << s.t;
    } else {
      ASSERT_EQ(after.y_int, before.y_int + sc.dt * rate.y_int) << "t = " << s.t;
      ASSERT_EQ(after.z_int, before.z_int + sc.dt * rate.z_int) << "t = " << s.t;
      moved += after.y_int != before.y_int ? 1 : 0;
    }
  }
  EXPECT_GT(saturated, 20);
  EXPECT_GT(moved, 1000);
}

}  // namespace
}  // namespace handy
