// Test fixtures: the RSM vehicle built in code (paper Table 1 and docs/conventions.md
// section 3), so that the core tests do not depend on the file loader. The loader's own test
// checks that vehicles/rsm.yaml gives exactly these parameters.
#pragma once

#include <initializer_list>
#include <memory>
#include <random>

#include "handy/common/angles.h"
#include "handy/control/handy_controller.h"
#include "handy/kinematics/kinematics.h"
#include "handy/model/vehicle_model.h"

namespace handy::testing {

inline VehicleParams RsmParams() {
  VehicleParams p;
  p.name = "RSM";
  p.mass = 18.7;                            // Table 1
  p.r_G = Vector3(0.0, 0.0, 0.0125);        // Table 1
  const double m = 18.7, r = 0.1, L = 0.6;  // hull cylinder (docs/conventions.md section 3)
  p.inertia_G =
      Vector3(m * r * r / 2.0, m * (3 * r * r + L * L) / 12.0, m * (3 * r * r + L * L) / 12.0)
          .asDiagonal();
  p.added_mass << -1.88, -18.8, -18.8, 0.0, -0.564, -0.564;            // Table 1
  p.quadratic_damping << -20.4, -156.0, -156.0, -0.388, -8.41, -8.41;  // Table 1
  p.weight = m * 9.81;
  p.buoyancy = 1025.0 * kPi * r * r * L * 9.81;  // 189.54 N
  const double R = 0.2;                          // thruster lever (Table 1 "Radius")
  p.thrusters = {{"T1", {-0.3, -R, 0.0}, {1, 0, 0}},
                 {"T2", {-0.3, R, 0.0}, {1, 0, 0}},
                 {"T3", {0.0, -R, 0.0}, {0, 0, 1}},
                 {"T4", {0.0, R, 0.0}, {0, 0, 1}}};
  return p;
}

inline std::shared_ptr<const VehicleModel> RsmModel() {
  return std::make_shared<const VehicleModel>(RsmParams());
}

// DOF indices, for readable masks.
inline constexpr int kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5;

/// A mask with the given DOFs set (0-based: kRoll = 3, kYaw = 5).
inline DofMask Mask(std::initializer_list<int> dofs) {
  DofMask m = DofMask::Zero();
  for (int d : dofs) m(d) = 1.0;
  return m;
}

/// h_OB of RSM (paper eq. 23) and the two solutions' h_E.
inline DofMask RsmActuated() { return (DofMask() << 1, 0, 1, 1, 0, 1).finished(); }
inline DofMask HeP() { return (DofMask() << 1, 1, 1, 0, 0, 1).finished(); }
inline DofMask HeR() { return (DofMask() << 1, 1, 1, 1, 0, 0).finished(); }

/// Seeded random helpers (deterministic: fixed seed per test).
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(unsigned seed = 42) : gen(seed) {}
  double Uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  Vector6 Vec6(double a, double b) {
    Vector6 v;
    for (int i = 0; i < 6; ++i) v(i) = Uniform(a, b);
    return v;
  }
  Vector3 Vec3(double a, double b) {
    Vector3 v;
    for (int i = 0; i < 3; ++i) v(i) = Uniform(a, b);
    return v;
  }
  /// A pose with |roll|, |pitch| < 1.2 rad (away from the Euler singularity).
  Vector6 Pose() {
    Vector6 eta = Vec6(-5.0, 5.0);
    eta(3) = Uniform(-1.2, 1.2);
    eta(4) = Uniform(-1.2, 1.2);
    eta(5) = Uniform(-3.1, 3.1);
    return eta;
  }
};

}  // namespace handy::testing
