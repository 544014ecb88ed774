// The plant's perturbation of the controller's vehicle: the defaults change nothing (bit for
// bit), each factor, offset and tilt acts on exactly its parameter, the terms the controller does
// not know are added, and bad perturbations are refused by key (an indefinite M included).
#include "handy/model/perturbation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

using testing::RsmParams;

void ExpectSameParams(const VehicleParams& a, const VehicleParams& b) {
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.r_G, b.r_G);
  EXPECT_EQ(a.r_B, b.r_B);
  EXPECT_EQ(a.inertia_G, b.inertia_G);
  EXPECT_EQ(a.added_mass, b.added_mass);
  EXPECT_EQ(a.added_mass_off_diagonal, b.added_mass_off_diagonal);
  EXPECT_EQ(a.linear_damping, b.linear_damping);
  EXPECT_EQ(a.quadratic_damping, b.quadratic_damping);
  EXPECT_EQ(a.weight, b.weight);
  EXPECT_EQ(a.buoyancy, b.buoyancy);
  ASSERT_EQ(a.thrusters.size(), b.thrusters.size());
  for (size_t k = 0; k < a.thrusters.size(); ++k) {
    EXPECT_EQ(a.thrusters[k].position, b.thrusters[k].position);
    EXPECT_EQ(a.thrusters[k].direction, b.thrusters[k].direction);
  }
}

TEST(Perturb, TheDefaultsChangeNothing) {
  VehicleParams p = RsmParams();
  p.linear_damping << -0.0, -1.0, 0.0, -0.0, -0.5, -0.0;  // signed zeros stay as they are
  const VehicleParams q = Perturb(p, VehiclePerturbation{});
  ExpectSameParams(p, q);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(std::signbit(q.linear_damping(i)), std::signbit(p.linear_damping(i)));
  EXPECT_EQ(VehicleModel(q).M_inv(), VehicleModel(p).M_inv());
}

TEST(Perturb, EachFactorAndOffsetActsOnItsParameter) {
  const VehicleParams p = RsmParams();
  VehiclePerturbation d;
  d.mass = 1.1;
  d.inertia = 0.9;
  d.added_mass << 1.0, 1.2, 1.0, 1.0, 0.5, 1.0;
  d.linear_damping.setConstant(3.0);  // RSM has none: 3 x 0 stays 0
  d.quadratic_damping << 1.0, 1.0, 2.0, 1.0, 1.0, 1.0;
  d.buoyancy = 1.01;
  d.r_G_offset = Vector3(0.001, 0.0, -0.002);
  d.r_B_offset = Vector3(0.0, 0.003, 0.0);
  d.extra_linear_damping << -1.0, 0.0, 0.0, 0.0, 0.0, -0.25;
  const VehicleParams q = Perturb(p, d);
  EXPECT_EQ(q.mass, 18.7 * 1.1);
  EXPECT_EQ(q.weight, p.weight * 1.1);  // W = m g
  EXPECT_EQ(q.inertia_G, p.inertia_G * 0.9);
  EXPECT_EQ(q.added_mass(1), -18.8 * 1.2);
  EXPECT_EQ(q.added_mass(4), -0.564 * 0.5);
  EXPECT_EQ(q.added_mass(0), p.added_mass(0));
  EXPECT_EQ(q.quadratic_damping(2), -156.0 * 2.0);
  EXPECT_EQ(q.quadratic_damping(1), p.quadratic_damping(1));
  EXPECT_EQ(q.linear_damping, d.extra_linear_damping);
  EXPECT_EQ(q.buoyancy, p.buoyancy * 1.01);
  EXPECT_EQ(q.r_G, p.r_G + d.r_G_offset);
  EXPECT_EQ(q.r_B, p.r_B + d.r_B_offset);
  // The model built from it: M(0,0) = 1.1 m - X_udot.
  EXPECT_DOUBLE_EQ(VehicleModel(q).M()(0, 0), 18.7 * 1.1 + 1.88);
}

TEST(Perturb, ThrusterOffsetsAndTiltsMoveItsColumnOfB) {
  const VehicleParams p = RsmParams();
  VehiclePerturbation d;
  d.thrusters.push_back({"T2", Vector3(0.01, 0.0, -0.02), Vector3(0.0, 0.0, 10.0)});
  d.thrusters.push_back({"T3", Vector3::Zero(), Vector3(5.0, 0.0, 0.0)});
  const VehicleParams q = Perturb(p, d);
  EXPECT_EQ(q.thrusters[1].position, p.thrusters[1].position + Vector3(0.01, 0.0, -0.02));
  // T2 pushes along +x; a yaw tilt of 10 deg turns it to (cos 10, sin 10, 0).
  EXPECT_LT(
      (q.thrusters[1].direction - Vector3(std::cos(Rad(10.0)), std::sin(Rad(10.0)), 0.0)).norm(),
      1e-15);
  // T3 pushes along +z; a roll tilt of 5 deg about x turns it to (0, -sin 5, cos 5).
  EXPECT_LT(
      (q.thrusters[2].direction - Vector3(0.0, -std::sin(Rad(5.0)), std::cos(Rad(5.0)))).norm(),
      1e-15);
  EXPECT_EQ(q.thrusters[0].direction, p.thrusters[0].direction);  // the others untouched
  EXPECT_EQ(q.thrusters[3].position, p.thrusters[3].position);
  // B's column of T2 is [d; r x d] of the moved, tilted thruster. Tilted, RSM's thrusters
  // actuate no DOF independently: a plant, not a controller's vehicle.
  EXPECT_THROW(VehicleModel{q}, ConfigError);
  const VehicleModel model(q, VehicleRole::kPlant);
  const Vector3 r = q.thrusters[1].position, dir = q.thrusters[1].direction;
  EXPECT_LT((model.B().col(1).head<3>() - dir).norm(), 1e-15);
  EXPECT_LT((model.B().col(1).tail<3>() - r.cross(dir)).norm(), 1e-15);
}

TEST(Perturb, OffDiagonalAddedMassTheControllerDoesNotKnow) {
  VehiclePerturbation d;
  d.extra_added_mass << -0.3, 0.0, 0.2, 0.0, -0.8, 0.05;  // X_wdot, Z_qdot, Y_rdot = N_vdot, K_rdot
  EXPECT_FALSE(IsIdentity(d));
  const VehicleParams q = Perturb(RsmParams(), d);
  const VehicleModel model(q);
  EXPECT_EQ(model.M_A()(1, 5), 0.8);
  EXPECT_EQ(model.M_A()(5, 1), 0.8);
  EXPECT_EQ(model.M_A()(0, 2), 0.3);
  EXPECT_EQ(model.M_A()(2, 0), 0.3);
  EXPECT_EQ(model.M_A()(2, 4), -0.2);
  EXPECT_EQ(model.M_A()(4, 2), -0.2);
  EXPECT_EQ(model.M_A()(3, 5), -0.05);
  EXPECT_EQ(model.M_A()(0, 4), 0.0);
  EXPECT_EQ(model.M_A()(1, 3), 0.0);
  EXPECT_EQ(model.M_A().diagonal(), -RsmParams().added_mass);
  EXPECT_EQ(model.M_A(), model.M_A().transpose());
}

TEST(Perturb, BadPerturbationsAreRefusedByKey) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto key_of = [](const VehiclePerturbation& d) -> std::string {
    try {
      Perturb(RsmParams(), d);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return "";
  };
  VehiclePerturbation d;
  EXPECT_TRUE(IsIdentity(d));
  EXPECT_EQ(key_of(d), "");
  d.mass = 0.0;
  EXPECT_EQ(key_of(d), "mass");
  d = {};
  d.inertia = nan;
  EXPECT_EQ(key_of(d), "inertia");
  d = {};
  d.buoyancy = -1.0;
  EXPECT_EQ(key_of(d), "buoyancy");
  d = {};
  d.added_mass(2) = -0.5;
  EXPECT_EQ(key_of(d), "added_mass[2]");
  d = {};
  d.quadratic_damping(5) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(key_of(d), "quadratic_damping[5]");
  d = {};
  d.r_G_offset(1) = nan;
  EXPECT_EQ(key_of(d), "cg_offset");
  d = {};
  d.extra_linear_damping(0) = 0.5;  // would feed energy in
  EXPECT_EQ(key_of(d), "extra_linear_damping[0]");
  d = {};
  d.thrusters.push_back({"T9", Vector3::Zero(), Vector3::Zero()});
  EXPECT_EQ(key_of(d), "thrusters[0].name");
  d = {};
  d.thrusters.push_back({"T1", Vector3::Zero(), Vector3::Zero()});
  d.thrusters.push_back({"T1", Vector3::Zero(), Vector3::Zero()});
  EXPECT_EQ(key_of(d), "thrusters[1].name");
  d = {};
  d.thrusters.push_back({"T1", Vector3::Zero(), Vector3(nan, 0.0, 0.0)});
  EXPECT_EQ(key_of(d), "thrusters[0].tilt_deg");
  // A perturbation that makes M indefinite is refused by the vehicle's check.
  d = {};
  d.extra_added_mass(4) = -50.0;  // Y_rdot
  EXPECT_EQ(key_of(d), "added_mass");
  // Scaling every added mass to 0 keeps M = M_RB positive definite: allowed.
  d = {};
  d.added_mass.setZero();
  EXPECT_EQ(key_of(d), "");
}

TEST(Perturb, AFactorJustBelowZeroIsPrintedAsItIs) {
  VehiclePerturbation d;
  d.mass = -1e-9;
  try {
    Perturb(RsmParams(), d);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("got -1e-09"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handy
