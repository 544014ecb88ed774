// Static stability at speed (Munk moment against the restoring moment) and lever-arm warnings.
#include "handy/model/stability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "handy/actuation/thrusters.h"
#include "testing/fixtures.h"
#include "testing/shipped_vehicles.h"

namespace handy {
namespace {

using testing::kPitch;
using testing::kRoll;
using testing::kYaw;

// Independent closed form for diagonal added mass (docs/conventions.md section 3):
// pitch k(U) = (z_G W - z_B B) - (X_udot - Z_wdot) U^2, roll k = z_G W - z_B B (a roll about
// the velocity axis leaves the flow along x), yaw k = -(X_udot - Y_vdot) U^2.
struct ClosedForm {
  double restoring, pitch_c, yaw_c;
};
ClosedForm Expected(const VehicleParams& p) {
  return {p.r_G.z() * p.weight - p.r_B.z() * p.buoyancy, p.added_mass(0) - p.added_mass(2),
          p.added_mass(0) - p.added_mass(1)};
}

void CheckAgainstClosedForm(const VehicleParams& params, double U) {
  const VehicleModel model(params);
  const ClosedForm f = Expected(params);
  const StabilityReport r = CheckStaticStability(model, U, DofMask::Zero());
  const double tol = 1e-6 * std::max(1.0, std::abs(f.restoring));
  EXPECT_NEAR(r.rotations[0].at_speed, f.restoring, tol) << params.name;
  EXPECT_NEAR(r.rotations[1].at_rest, f.restoring, tol) << params.name;
  EXPECT_NEAR(r.rotations[1].munk_coefficient, f.pitch_c, 1e-5) << params.name;
  EXPECT_NEAR(r.rotations[1].at_speed, f.restoring - f.pitch_c * U * U, tol) << params.name;
  EXPECT_NEAR(r.rotations[2].at_rest, 0.0, 1e-6) << params.name;
  EXPECT_NEAR(r.rotations[2].munk_coefficient, f.yaw_c, 1e-5) << params.name;
}

TEST(StaticStability, RsmPitchUnstableAboveAbout037) {
  const VehicleModel model(testing::RsmParams());
  // (X_udot - Z_wdot) = -1.88 + 18.8 = 16.92; z_G W = 0.0125 * 18.7 * 9.81 = 2.293 N m/rad.
  const double k0 = 0.0125 * 18.7 * 9.81, c = 16.92;
  const StabilityReport slow = CheckStaticStability(model, 0.25, testing::RsmActuated());
  const RotationStiffness& pitch = slow.rotations[1];
  EXPECT_EQ(pitch.dof, kPitch);
  EXPECT_NEAR(pitch.at_rest, k0, 1e-6);
  EXPECT_NEAR(pitch.munk_coefficient, c, 1e-5);
  EXPECT_NEAR(pitch.critical_speed, std::sqrt(k0 / c), 1e-6);
  EXPECT_NEAR(pitch.critical_speed, 0.368, 0.001);
  EXPECT_TRUE(pitch.stable);
  EXPECT_TRUE(slow.warnings.empty());
  const StabilityReport fast = CheckStaticStability(model, 0.5, testing::RsmActuated());
  EXPECT_FALSE(fast.rotations[1].stable);
  ASSERT_EQ(fast.warnings.size(), 1u);  // pitch only: yaw is neutral but actuated
  EXPECT_NE(fast.warnings[0].find("pitch is not actuated"), std::string::npos) << fast.warnings[0];
  EXPECT_NE(fast.warnings[0].find("above 0.368 m/s"), std::string::npos) << fast.warnings[0];
  // Just below and above the critical speed.
  EXPECT_TRUE(CheckStaticStability(model, 0.367, testing::RsmActuated()).rotations[1].stable);
  EXPECT_FALSE(CheckStaticStability(model, 0.369, testing::RsmActuated()).rotations[1].stable);
}

TEST(StaticStability, MatchesClosedFormForShippedVehicles) {
  for (const char* f :
       {"rsm.yaml", "bluerov2.yaml", "torpedo-x4.yaml", "rsm-failed-vertical.yaml"}) {
    for (double U : {0.0, 0.25, 0.6}) CheckAgainstClosedForm(testing::LoadShipped(f), U);
  }
}

TEST(StaticStability, ZeroedMunkMomentNeverDestabilises) {
  VehicleParams p = testing::RsmParams();
  p.munk_moment = false;
  const StabilityReport r = CheckStaticStability(VehicleModel(p), 2.0, testing::RsmActuated());
  EXPECT_NEAR(r.rotations[1].munk_coefficient, 0.0, 1e-6);
  EXPECT_TRUE(std::isinf(r.rotations[1].critical_speed));
  EXPECT_TRUE(r.warnings.empty());
}

TEST(StaticStability, UnactuatedYawIsNeutralAtRest) {
  // RSM with yaw declared unactuated: no restoring moment in yaw at all.
  DofMask actuated = testing::RsmActuated();
  actuated(kYaw) = 0.0;
  const StabilityReport r = CheckStaticStability(VehicleModel(testing::RsmParams()), 0.1, actuated);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("yaw is not actuated"), std::string::npos);
  EXPECT_NE(r.warnings[0].find("no restoring moment even at rest"), std::string::npos);
  EXPECT_EQ(r.rotations[0].dof, kRoll);
}

TEST(LeverArm, WarnsBelowThresholdOnly) {
  // Roll (x-axis) makes sway (y) through e_z.
  EXPECT_EQ(LeverAxis(kRoll, 1), 2);
  EXPECT_EQ(LeverAxis(kYaw, 1), 0);
  EXPECT_EQ(LeverAxis(kPitch, 2), 0);
  EXPECT_EQ(LeverAxis(kRoll, 0), -1);  // same axis (rule 3)
  const auto w = LeverArmWarning(Vector3(0.2, 0, 0.02), kRoll, 1);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("e_z = 0.02 m"), std::string::npos) << *w;
  EXPECT_NE(w->find("50 rad/s per m/s"), std::string::npos) << *w;
  EXPECT_FALSE(LeverArmWarning(Vector3(0.2, 0, 0.06), kRoll, 1).has_value());
  EXPECT_FALSE(LeverArmWarning(Vector3(0.2, 0, 0.0), kRoll, 1).has_value());  // rule 1 instead
  EXPECT_TRUE(LeverArmWarning(Vector3(0.2, 0, 0.06), kRoll, 1, 0.1).has_value());
}

}  // namespace
}  // namespace handy
