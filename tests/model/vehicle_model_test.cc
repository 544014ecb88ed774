// The vehicle model of paper eq. (7): mass matrix, Coriolis, damping, restoring forces, and the
// energy balance dE/dt = -nuᵀ D(nu) nu that they imply together (tau = 0).
#include "handy/model/vehicle_model.h"

#include "handy/common/error.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "handy/sim/rk4.h"
#include "testing/fixtures.h"

namespace handy {
namespace {

using testing::Rng;
using testing::RsmParams;

/// Fossen (2021) eq. (3.44) written out entry by entry, with the inertia about the origin from
/// the parallel-axis theorem I_O = I_G + m (|r_G|^2 I - r_G r_Gᵀ).
Matrix6 FossenRigidBodyMass(double m, const Vector3& rg, const Matrix3& I_G) {
  const double xg = rg.x(), yg = rg.y(), zg = rg.z();
  const Matrix3 I_O = I_G + m * (rg.squaredNorm() * Matrix3::Identity() - rg * rg.transpose());
  Matrix6 M;
  M << m, 0, 0, 0, m * zg, -m * yg,                         //
      0, m, 0, -m * zg, 0, m * xg,                          //
      0, 0, m, m * yg, -m * xg, 0,                          //
      0, -m * zg, m * yg, I_O(0, 0), I_O(0, 1), I_O(0, 2),  //
      m * zg, 0, -m * xg, I_O(1, 0), I_O(1, 1), I_O(1, 2),  //
      -m * yg, m * xg, 0, I_O(2, 0), I_O(2, 1), I_O(2, 2);
  return M;
}

VehicleParams NeutrallyBuoyant() {
  VehicleParams p = RsmParams();
  p.weight = p.buoyancy;  // W = B: no net vertical force, so the vehicle can hover
  return p;
}

/// Off-diagonal added mass: sway-yaw and heave-pitch coupling (symmetric, zero diagonal).
Matrix6 SwayYawCoupling(double Y_rdot, double Z_qdot) {
  Matrix6 A = Matrix6::Zero();
  A(1, 5) = A(5, 1) = Y_rdot;  // Y_rdot = N_vdot
  A(2, 4) = A(4, 2) = Z_qdot;  // Z_qdot = M_wdot
  return A;
}

TEST(VehicleModel, MassMatrixSymmetricPositiveDefinite) {
  const auto model = testing::RsmModel();
  const Matrix6& M = model->M();
  EXPECT_EQ(M, M.transpose());
  Eigen::LLT<Matrix6> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(M).eigenvalues().minCoeff(), 0.0);
  EXPECT_LT((model->M_inv() * M - Matrix6::Identity()).norm(), 1e-12);
  // M = M_RB + M_A with M_A = -diag(X_udot, ..., N_rdot) (Table 1).
  EXPECT_EQ(model->M_A(), Matrix6((-model->params().added_mass).asDiagonal()));
  EXPECT_EQ(M, model->M_RB() + model->M_A());
  EXPECT_DOUBLE_EQ(M(0, 0), 18.7 + 1.88);
  EXPECT_DOUBLE_EQ(M(1, 1), 18.7 + 18.8);
}

TEST(VehicleModel, RigidBodyMassMatchesFossenForm) {
  const VehicleParams p = RsmParams();
  const auto model = testing::RsmModel();
  EXPECT_LT((model->M_RB() - FossenRigidBodyMass(p.mass, p.r_G, p.inertia_G)).norm(), 1e-12);
  // RSM's CG straight below the origin: the only coupling terms are m z_G in (0,4), (1,3).
  EXPECT_DOUBLE_EQ(model->M_RB()(0, 4), 18.7 * 0.0125);
  EXPECT_DOUBLE_EQ(model->M_RB()(1, 3), -18.7 * 0.0125);
  EXPECT_DOUBLE_EQ(model->M_RB()(3, 3), p.inertia_G(0, 0) + 18.7 * 0.0125 * 0.0125);
  // A general CG offset and a full inertia matrix.
  Rng rng(21);
  for (int n = 0; n < 100; ++n) {
    const Vector3 rg = rng.Vec3(-0.2, 0.2);
    Matrix3 A = Matrix3::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) = rng.Uniform(-1.0, 1.0);
    const Matrix3 I_G = A * A.transpose() + 0.1 * Matrix3::Identity();
    const double m = rng.Uniform(1.0, 50.0);
    EXPECT_LT((RigidBodyMassMatrix(m, rg, I_G) - FossenRigidBodyMass(m, rg, I_G)).norm(), 1e-12);
  }
}

TEST(VehicleModel, CoriolisIsSkewSymmetricAndDoesNoWork) {
  const auto model = testing::RsmModel();
  Rng rng(22);
  for (int n = 0; n < 500; ++n) {
    const Vector6 nu = rng.Vec6(-2.0, 2.0);
    // nuᵀ C(nu) nu = 0 for the total, the rigid-body and the added-mass parts (Munk moment on).
    const double scale = nu.squaredNorm() * model->M().norm();
    EXPECT_NEAR(nu.dot(model->Coriolis(nu)), 0.0, 1e-13 * scale);
    EXPECT_NEAR(nu.dot(model->CoriolisRigidBody(nu)), 0.0, 1e-13 * scale);
    EXPECT_NEAR(nu.dot(model->CoriolisAddedMass(nu)), 0.0, 1e-13 * scale);
    for (const Matrix6* M : {&model->M(), &model->M_RB(), &model->M_A()}) {
      const Matrix6 C = CoriolisMatrix(*M, nu);
      EXPECT_EQ(C, Matrix6(-C.transpose()));
      EXPECT_LT((C * nu - CoriolisForce(*M, nu)).norm(), 1e-12 * (1.0 + scale));
    }
    EXPECT_LT(
        (model->Coriolis(nu) - model->CoriolisRigidBody(nu) - model->CoriolisAddedMass(nu)).norm(),
        1e-12 * (1.0 + scale));
  }
}

TEST(VehicleModel, RestoringVanishesWhenLevelAndNeutral) {
  Rng rng(23);
  for (int n = 0; n < 200; ++n) {
    VehicleParams p = NeutrallyBuoyant();
    // CG and CB on one vertical line of the body, CG below or above.
    const Vector2 xy{rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1)};
    p.r_B << xy, rng.Uniform(-0.05, 0.05);
    p.r_G << xy, rng.Uniform(-0.05, 0.05);
    const VehicleModel model(p);
    Vector6 eta = rng.Pose();
    eta(3) = eta(4) = 0.0;  // level, any yaw and position
    EXPECT_LT(model.Restoring(eta).norm(), 1e-12) << "r_G = " << p.r_G.transpose();
  }
  // CG below the origin: a roll (pitch) angle gives a moment of the same sign in g, so
  // M nu_dot = -g pushes back (restoring, paper section 2.3).
  const VehicleModel model(NeutrallyBuoyant());
  Vector6 eta = Vector6::Zero();
  eta(3) = 0.3;
  EXPECT_NEAR(model.Restoring(eta)(3), model.params().weight * 0.0125 * std::sin(0.3), 1e-12);
  eta(3) = 0.0;
  eta(4) = -0.2;
  EXPECT_NEAR(model.Restoring(eta)(4), model.params().weight * 0.0125 * std::sin(-0.2), 1e-12);
}

TEST(VehicleModel, RestoringIsTheGradientOfThePotential) {
  // dV/dt along eta_dot = J nu equals nuᵀ g(eta), V = Energy(eta, 0) = -W z_G + B z_B.
  Rng rng(24);
  const double h = 1e-5;
  for (int n = 0; n < 300; ++n) {
    VehicleParams p = RsmParams();
    p.r_G = rng.Vec3(-0.1, 0.1);
    p.r_B = rng.Vec3(-0.1, 0.1);
    p.weight = rng.Uniform(100.0, 300.0);
    p.buoyancy = rng.Uniform(100.0, 300.0);
    const VehicleModel model(p);
    const Vector6 eta = rng.Pose(), nu = rng.Vec6(-1.0, 1.0);
    const Vector6 eta_dot = KinematicMatrix(eta) * nu;
    const auto V = [&](const Vector6& e) { return model.Energy(e, Vector6::Zero()); };
    const double dVdt = (V(eta + h * eta_dot) - V(eta - h * eta_dot)) / (2.0 * h);
    // |V| ~ 1e3 J: round-off 1e-16 * 1e3 / h ~ 1e-8, truncation h^2 |V'''| ~ 1e-8.
    EXPECT_NEAR(nu.dot(model.Restoring(eta)), dVdt, 1e-6) << "sample " << n;
  }
}

TEST(VehicleModel, DampingIsDissipative) {
  VehicleParams p = RsmParams();
  p.linear_damping << -1.0, -2.0, -3.0, -0.1, -0.2, -0.3;
  const VehicleModel with_linear(p);
  const auto rsm = testing::RsmModel();
  Rng rng(25);
  for (int n = 0; n < 500; ++n) {
    const Vector6 nu = rng.Vec6(-2.0, 2.0);
    EXPECT_GT(nu.dot(rsm->Damping(nu)), 0.0);  // every Table 1 coefficient is < 0
    EXPECT_GT(nu.dot(with_linear.Damping(nu)), 0.0);
    // Table 1's quadratic terms exactly: D(nu) nu = -X_uu u|u|, ...
    for (int i = 0; i < 6; ++i) {
      EXPECT_DOUBLE_EQ(rsm->Damping(nu)(i),
                       -rsm->params().quadratic_damping(i) * nu(i) * std::abs(nu(i)));
    }
  }
  EXPECT_EQ(rsm->Damping(Vector6::Zero()), Vector6::Zero());
}

TEST(VehicleModel, EnergyNonIncreasingWithoutThrust) {
  // W = B and tau = 0: dE/dt = -nuᵀ D nu <= 0 (C does no work, g is the potential's gradient).
  const VehicleModel model(NeutrallyBuoyant());
  Rng rng(26);
  const double dt = 0.01;
  double worst_increase = -1e300;
  for (int trial = 0; trial < 5; ++trial) {
    Vector12 x = Vector12::Zero();
    x(2) = 2.0;
    x.tail<6>() = rng.Vec6(-0.5, 0.5);
    const Vector6 nu0 = x.tail<6>();
    const auto f = [&](double, const Vector12& s) {
      return model.StateDerivative(s, Vector6::Zero(), Vector3::Zero());
    };
    const double E0 = model.Energy(x.head<6>(), x.tail<6>());
    double E_prev = E0;
    for (int k = 0; k < 3000; ++k) {  // 30 s
      x = Rk4Step(f, k * dt, x, dt);
      const double E = model.Energy(x.head<6>(), x.tail<6>());
      worst_increase = std::max(worst_increase, E - E_prev);
      // RK4's local error is O(dt^5): with |nu| <= 0.5 it stays far below 1e-9 J per step
      // (measured: every step lost at least 1.5e-6 J; the undamped test below bounds the
      // integrator's own energy error).
      ASSERT_LT(E - E_prev, 1e-9) << "trial " << trial << " step " << k;
      E_prev = E;
    }
    // Started level (the potential's minimum): E0 - E_end <= the initial kinetic energy, and
    // damping takes at least half of it within 30 s.
    const double kinetic0 = 0.5 * nu0.dot(model.M() * nu0);
    EXPECT_GT(E0 - E_prev, 0.5 * kinetic0) << "trial " << trial;
    EXPECT_LT(E_prev, E0);
  }
  std::printf("largest per-step energy increase over 15000 RK4 steps: %.3e J\n", worst_increase);
}

TEST(VehicleModel, EnergyConservedWithoutDamping) {
  // Damping removed: C does no work and g is the potential's gradient, so E is conserved and
  // only RK4's error remains, O(dt^4) over the run; a wrong sign or term in C or g would
  // drift by O(1) of the kinetic energy instead.
  VehicleParams p = NeutrallyBuoyant();
  p.quadratic_damping.setZero();
  const VehicleModel model(p);
  Rng rng(29);
  const double dt = 0.01;
  double worst_relative = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    Vector12 x = Vector12::Zero();
    x(2) = 2.0;
    x.tail<6>() = rng.Vec6(-0.3, 0.3);
    const double kinetic0 = 0.5 * x.tail<6>().dot(model.M() * x.tail<6>());
    const double E0 = model.Energy(x.head<6>(), x.tail<6>());
    const auto f = [&](double, const Vector12& s) {
      return model.StateDerivative(s, Vector6::Zero(), Vector3::Zero());
    };
    double drift = 0.0;
    for (int k = 0; k < 3000; ++k) {  // 30 s
      x = Rk4Step(f, k * dt, x, dt);
      drift = std::max(drift, std::abs(model.Energy(x.head<6>(), x.tail<6>()) - E0));
    }
    worst_relative = std::max(worst_relative, drift / kinetic0);
    EXPECT_LT(drift, 1e-6 * kinetic0) << "trial " << trial;  // measured 9e-9
  }
  std::printf("undamped: largest |E - E0| over 30 s: %.2e of the initial kinetic energy\n",
              worst_relative);
}

TEST(VehicleModel, DriftingWithTheCurrentFeelsNoForce) {
  // nu = [J1ᵀ v_c; 0]: the relative velocity is zero, so with W = B (CG under CB) and tau = 0
  // the vehicle keeps drifting at the current's velocity.
  const VehicleModel model(NeutrallyBuoyant());
  const Vector3 vc(0.3, -0.2, 0.0);
  Rng rng(27);
  const double dt = 0.01;
  for (int trial = 0; trial < 5; ++trial) {
    Vector12 x = Vector12::Zero();
    x.head<6>() = rng.Pose();
    x(3) = x(4) = 0.0;  // level
    x.segment<3>(6) = RotationBodyToNed(EulerTrig(x.segment<3>(3))).transpose() * vc;
    const Vector12 x0 = x;
    EXPECT_LT(model.Acceleration(x.head<6>(), x.tail<6>(), Vector6::Zero(), vc).norm(), 1e-13);
    const auto f = [&](double, const Vector12& s) {
      return model.StateDerivative(s, Vector6::Zero(), vc);
    };
    for (int k = 0; k < 1000; ++k) x = Rk4Step(f, k * dt, x, dt);
    EXPECT_LT((x.tail<6>() - x0.tail<6>()).norm(), 1e-12);
    EXPECT_LT((x.head<3>() - x0.head<3>() - 10.0 * vc).norm(), 1e-10);
    EXPECT_LT((x.segment<3>(3) - x0.segment<3>(3)).norm(), 1e-12);
  }
  // The same velocity in still water is damped: the current is what makes it force-free.
  Vector6 nu = Vector6::Zero();
  nu.head<3>() = vc;
  EXPECT_GT(model.Acceleration(Vector6::Zero(), nu, Vector6::Zero(), Vector3::Zero()).norm(), 0.1);
}

// Under a current the model is M_RB nu_dot + C_RB(nu) nu + M_A nu_r_dot + C_A(nu_r) nu_r +
// D(nu_r) nu_r + g(eta) = tau with nu_r = nu - [R(Theta)ᵀ v_c; 0] (Fossen 2021 section 10.3):
// the current is constant in NED, but in the body frame it turns while the body rotates, so
// nu_r_dot = nu_dot - d/dt(R ᵀ v_c). Checked with that derivative taken by central differences
// of nu_r along the motion (eta_dot = J(eta) nu, nu_dot from Acceleration), and C, D written
// out independently (the matrix form of C, the damping from the coefficients), at non-zero
// angular velocity, with and without the Munk moment.
TEST(VehicleModel, CurrentEntersThroughTheRateOfTheRelativeVelocity) {
  Rng rng(30);
  const double kH = 1e-6;
  for (const bool munk : {true, false})
    for (const bool coupled : {false, true}) {  // with off-diagonal added mass too
      VehicleParams p = RsmParams();
      p.munk_moment = munk;
      if (coupled) p.added_mass_off_diagonal = SwayYawCoupling(-0.8, 0.5);
      p.linear_damping << -1.0, -2.0, -3.0, -0.1, -0.2, -0.3;  // both damping terms in play
      const VehicleModel model(p);
      double smallest_rotation_term = 1e300;
      for (int trial = 0; trial < 50; ++trial) {
        Vector6 eta = rng.Pose();
        eta(3) = rng.Uniform(-0.5, 0.5);
        eta(4) = rng.Uniform(-0.5, 0.5);
        Vector6 nu = rng.Vec6(-0.5, 0.5);
        nu.tail<3>() = rng.Vec3(-0.5, 0.5);  // rotating
        const Vector3 vc = rng.Vec3(-0.5, 0.5);
        const Vector6 tau = rng.Vec6(-10.0, 10.0);
        const Vector6 nu_dot = model.Acceleration(eta, nu, tau, vc);
        const Vector6 eta_dot = KinematicMatrix(eta) * nu;
        const auto relative = [&](double h) {
          Vector6 nu_r = nu + h * nu_dot;
          nu_r.head<3>() -=
              RotationBodyToNed(EulerTrig((eta + h * eta_dot).tail<3>())).transpose() * vc;
          return nu_r;
        };
        const Vector6 nu_r = relative(0.0);
        const Vector6 nu_r_dot = (relative(kH) - relative(-kH)) / (2.0 * kH);
        Vector6 C_A_nu_r = CoriolisMatrix(model.M_A(), nu_r) * nu_r;
        if (!munk) C_A_nu_r.tail<3>() -= nu_r.head<3>().cross((model.M_A() * nu_r).head<3>());
        const Vector6 D_nu_r = -(p.linear_damping.array() * nu_r.array() +
                                 p.quadratic_damping.array() * nu_r.array() * nu_r.array().abs())
                                    .matrix();
        const Vector6 lhs = model.M_RB() * nu_dot + CoriolisMatrix(model.M_RB(), nu) * nu +
                            model.M_A() * nu_r_dot + C_A_nu_r + D_nu_r + model.Restoring(eta);
        EXPECT_LT((lhs - tau).norm(), 1e-7) << "munk " << munk << " trial " << trial;
        // The rotation of the current in the body frame matters here: M_A (nu_r_dot - nu_dot).
        smallest_rotation_term =
            std::min(smallest_rotation_term, (model.M_A() * (nu_r_dot - nu_dot)).norm());
      }
      EXPECT_GT(smallest_rotation_term, 1e-3);
    }
}

// The quaternion plant's form (attitude as R, no Euler angles) is the same model: g from R
// equals eq. (4.6) in Euler angles, and nu_dot from R equals nu_dot from eta, with and without a
// current, off-centre CG and CB included.
TEST(VehicleModel, TheRotationFormIsTheEulerForm) {
  Rng rng(31);
  VehicleParams p = RsmParams();
  p.r_B = Vector3(0.01, -0.02, -0.03);  // every restoring moment component in play
  p.r_G = Vector3(-0.02, 0.015, 0.0125);
  p.linear_damping << -1.0, -2.0, -3.0, -0.1, -0.2, -0.3;
  const VehicleModel model(p);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector6 eta = rng.Pose();
    const Vector6 nu = rng.Vec6(-0.5, 0.5);
    const Vector6 tau = rng.Vec6(-10.0, 10.0);
    const Matrix3 R = RotationBodyToNed(EulerTrig(eta.tail<3>()));
    ASSERT_LT((model.RestoringFromRotation(R) - model.Restoring(eta)).cwiseAbs().maxCoeff(), 1e-12);
    for (const Vector3& vc : {Vector3(Vector3::Zero()), rng.Vec3(-0.5, 0.5)}) {
      const Vector6 a_euler = model.Acceleration(eta, nu, tau, vc);
      const Vector6 a_rotation = model.AccelerationFromRotation(R, nu, tau, vc);
      ASSERT_LT((a_rotation - a_euler).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    }
  }
}

TEST(VehicleModel, CurrentBranchIsContinuousAtZeroCurrent) {
  // Acceleration's relative-velocity branch must agree with the still-water branch as v_c -> 0.
  const auto model = testing::RsmModel();
  Rng rng(28);
  for (int n = 0; n < 200; ++n) {
    const Vector6 eta = rng.Pose(), nu = rng.Vec6(-1.0, 1.0), tau = rng.Vec6(-10.0, 10.0);
    const Vector3 tiny = 1e-12 * rng.Vec3(-1.0, 1.0);
    EXPECT_LT((model->Acceleration(eta, nu, tau, tiny) -
               model->Acceleration(eta, nu, tau, Vector3::Zero()))
                  .norm(),
              1e-9);
  }
}

// Finite-first validation: NaN fails every check. An overflowing mass matrix has NaN
// eigenvalues, which a check written as "refuse when min <= 0" lets through.
TEST(ValidateVehicleParams, AnOverflowingMassMatrixIsRefused) {
  VehicleParams p = RsmParams();
  p.mass = 1e300;
  p.r_G = Vector3(0.0, 0.0, 1e10);  // m z_G = inf in M_RB (Fossen 2021, eq. 3.44)
  p.weight = 1.0;
  p.inertia_G = Matrix3::Identity();
  try {
    ValidateVehicleParams(p);
    FAIL() << "a mass matrix with infinite entries was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "mass");
  }
}

TEST(ValidateVehicleParams, NaNFailsEveryCheck) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto key_of = [](const VehicleParams& p) -> std::string {
    try {
      ValidateVehicleParams(p);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return "";
  };
  VehicleParams p = RsmParams();
  EXPECT_EQ(key_of(p), "");
  p.mass = nan;
  EXPECT_EQ(key_of(p), "mass");
  p = RsmParams();
  p.weight = nan;
  EXPECT_EQ(key_of(p), "weight");
  p = RsmParams();
  p.buoyancy = nan;
  EXPECT_EQ(key_of(p), "buoyancy");
  p = RsmParams();
  p.thrusters[1].max_force = nan;
  EXPECT_NE(key_of(p), "");
  p = RsmParams();
  p.thrusters[1].name = p.thrusters[0].name;  // one timeseries column F_<name> for two
  EXPECT_NE(key_of(p).find("name"), std::string::npos);
  p = RsmParams();
  p.thrusters[0].name = p.thrusters[1].name = "";
  EXPECT_NE(key_of(p).find("name"), std::string::npos);  // two empty names are duplicates too
}

// A full added-mass matrix: the off-diagonal derivatives (e.g. Y_rdot = N_vdot, Fossen 2021,
// eq. 6.42) enter M_A, hence M, C_A (Thm 3.2) and the energy; without them M_A is -diag exactly.

TEST(VehicleModel, OffDiagonalAddedMassEntersMAndTheCoriolisTerm) {
  VehicleParams p = RsmParams();
  p.added_mass_off_diagonal = SwayYawCoupling(-0.8, 0.5);
  const VehicleModel model(p);
  Matrix6 M_A = Matrix6((-p.added_mass).asDiagonal());
  M_A(1, 5) = M_A(5, 1) = 0.8;
  M_A(2, 4) = M_A(4, 2) = -0.5;
  EXPECT_EQ(model.M_A(), M_A);
  EXPECT_EQ(model.M(), model.M_RB() + M_A);
  EXPECT_LT((model.M_inv() * model.M() - Matrix6::Identity()).norm(), 1e-12);
  // C_A from the full M_A: the Coriolis force is Fossen's parametrisation of M_RB + M_A, and
  // it does no work.
  Rng rng(31);
  for (int n = 0; n < 200; ++n) {
    const Vector6 nu = rng.Vec6(-1.0, 1.0);
    EXPECT_LT(
        (model.Coriolis(nu) - CoriolisForce(model.M_RB(), nu) - CoriolisForce(M_A, nu)).norm(),
        1e-12);
    EXPECT_NEAR(nu.dot(model.Coriolis(nu)), 0.0, 1e-12);
  }
  // And the acceleration uses that M: M nu_dot = tau - C nu - D nu - g.
  const Vector6 eta = rng.Pose(), nu = rng.Vec6(-0.5, 0.5), tau = rng.Vec6(-5.0, 5.0);
  const Vector6 nu_dot = model.Acceleration(eta, nu, tau, Vector3::Zero());
  EXPECT_LT(
      (model.M() * nu_dot - (tau - model.Coriolis(nu) - model.Damping(nu) - model.Restoring(eta)))
          .norm(),
      1e-10);
  // A zero off-diagonal part is the diagonal model, bit for bit.
  const auto rsm = testing::RsmModel();
  VehicleParams zero = RsmParams();
  zero.added_mass_off_diagonal.setZero();
  const VehicleModel diagonal(zero);
  EXPECT_EQ(diagonal.M_A(), rsm->M_A());
  EXPECT_EQ(diagonal.M_inv(), rsm->M_inv());
  EXPECT_EQ(diagonal.Acceleration(eta, nu, tau, Vector3::Zero()),
            rsm->Acceleration(eta, nu, tau, Vector3::Zero()));
}

TEST(VehicleModel, EnergyConservedWithOffDiagonalAddedMass) {
  // As EnergyConservedWithoutDamping, with sway-yaw and heave-pitch coupling: E = 1/2 nuᵀ M nu
  // + V is conserved only if M, C_A and the inverse all use the same full M_A.
  VehicleParams p = NeutrallyBuoyant();
  p.quadratic_damping.setZero();
  p.added_mass_off_diagonal = SwayYawCoupling(-0.8, 0.5);
  const VehicleModel model(p);
  Rng rng(32);
  const double dt = 0.01;
  for (int trial = 0; trial < 3; ++trial) {
    Vector12 x = Vector12::Zero();
    x(2) = 2.0;
    x.tail<6>() = rng.Vec6(-0.3, 0.3);
    const double kinetic0 = 0.5 * x.tail<6>().dot(model.M() * x.tail<6>());
    const double E0 = model.Energy(x.head<6>(), x.tail<6>());
    const auto f = [&](double, const Vector12& s) {
      return model.StateDerivative(s, Vector6::Zero(), Vector3::Zero());
    };
    double drift = 0.0;
    for (int k = 0; k < 3000; ++k) {
      x = Rk4Step(f, k * dt, x, dt);
      drift = std::max(drift, std::abs(model.Energy(x.head<6>(), x.tail<6>()) - E0));
    }
    EXPECT_LT(drift, 1e-6 * kinetic0) << "trial " << trial;
  }
}

TEST(ValidateVehicleParams, OffDiagonalAddedMassMustBeSymmetricWithoutDiagonal) {
  auto key_of = [](const VehicleParams& p) -> std::string {
    try {
      ValidateVehicleParams(p);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return "";
  };
  VehicleParams p = RsmParams();
  p.added_mass_off_diagonal = SwayYawCoupling(-0.8, 0.5);
  EXPECT_EQ(key_of(p), "");
  p.added_mass_off_diagonal(1, 5) = -0.7;  // Y_rdot != N_vdot
  EXPECT_EQ(key_of(p), "added_mass");
  p.added_mass_off_diagonal = SwayYawCoupling(-0.8, 0.5);
  p.added_mass_off_diagonal(3, 3) = -0.1;  // the diagonal is added_mass's
  EXPECT_EQ(key_of(p), "added_mass");
  p.added_mass_off_diagonal = SwayYawCoupling(-50.0, 0.0);  // M no longer positive definite
  EXPECT_EQ(key_of(p), "added_mass");
  p.added_mass_off_diagonal = SwayYawCoupling(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(key_of(p), "added_mass");
}

TEST(VehicleModel, StateDerivativeIsTheEigenExpressionsBitForBit) {
  // StateDerivative's plain-double path (no current, Munk moment on) must give exactly the bits
  // of eq. (1) and (7) written with Eigen: EtaDot, M⁻¹ (tau - C(nu) nu - D(nu) nu - g). A sum
  // taken in another order differs in the last bit for a few percent of the states.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
  // With fused multiply-adds (-march=native, or aarch64, where GCC contracts a * b + c) the
  // compiler fuses Eigen's products and the plain loops differently: equal to rounding only.
  GTEST_SKIP() << "a build with FMA contraction: the two paths round differently";
#endif
  VehicleParams coupled = RsmParams();
  coupled.added_mass_off_diagonal = SwayYawCoupling(-0.8, 0.5);
  coupled.r_G = Vector3(0.01, -0.02, 0.03);  // a full M: every product term counts
  Rng rng(23);
  for (const VehicleParams& p : {RsmParams(), coupled}) {
    const VehicleModel model(p);
    long differing = 0;
    for (int n = 0; n < 20000; ++n) {
      Vector12 x;
      x.head<6>() = rng.Vec6(-3.0, 3.0);  // one draw a statement: in order under any compiler
      x.tail<6>() = rng.Vec6(-2.0, 2.0);
      const Vector6 tau = rng.Vec6(-20.0, 20.0);
      const EulerTrig c(Vector3(x.segment<3>(3)));
      const Vector6 nu = x.tail<6>();
      Vector12 expected;
      expected << EtaDot(c, nu),
          model.M_inv() * (tau - model.Coriolis(nu) - model.Damping(nu) - model.Restoring(c));
      const Vector12 dx = model.StateDerivative(x, c, tau, Vector3::Zero());
      for (int i = 0; i < 12; ++i) differing += dx(i) != expected(i);
    }
    EXPECT_EQ(differing, 0) << "values of 240,000 that differ from the Eigen expressions";
  }
}

TEST(ValidateVehicleParams, SmallValuesAreQuotedAsGivenNotRoundedToZero) {
  // fmt's shortest form: std::to_string would print -1e-09 as "-0.000000".
  auto message_of = [](const VehicleParams& p) -> std::string {
    try {
      ValidateVehicleParams(p);
    } catch (const ConfigError& e) {
      return e.message();
    }
    return "";
  };
  VehicleParams p = RsmParams();
  p.mass = -1e-9;
  EXPECT_NE(message_of(p).find("got -1e-09"), std::string::npos) << message_of(p);
  p = RsmParams();
  p.linear_damping(3) = 2.5e-7;
  EXPECT_NE(message_of(p).find("got 2.5e-07 for roll"), std::string::npos) << message_of(p);
  p = RsmParams();
  p.quadratic_damping(5) = 1e-12;
  EXPECT_NE(message_of(p).find("got 1e-12 for yaw"), std::string::npos) << message_of(p);
  p = RsmParams();
  p.thrusters[0].min_force = 1e-6;
  p.thrusters[0].max_force = 5e-7;
  EXPECT_NE(message_of(p).find("min (1e-06) is greater than max (5e-07)"), std::string::npos)
      << message_of(p);
}

}  // namespace
}  // namespace handy
