#include "handy/model/perturbation.h"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <string>

#include "handy/common/angles.h"
#include "handy/common/error.h"
#include "handy/kinematics/kinematics.h"

namespace handy {
namespace {

void CheckFactor(double f, const std::string& key) {
  if (!std::isfinite(f) || !(f > 0.0)) {
    throw ConfigError(key, "expected a finite factor > 0, got " + fmt::format("{}", f));
  }
}

template <typename Vector>
void CheckFactors(const Vector& f, const std::string& key) {
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f(i)) || !(f(i) >= 0.0)) {
      throw ConfigError(key + "[" + std::to_string(i) + "]",
                        "expected a finite factor >= 0, got " + fmt::format("{}", f(i)));
    }
  }
}

template <typename Matrix>
void CheckFinite(const Matrix& m, const std::string& key) {
  if (!m.allFinite()) throw ConfigError(key, "expected finite values");
}

}  // namespace

bool IsIdentity(const VehiclePerturbation& d) {
  const VehiclePerturbation none;
  for (const ThrusterPerturbation& t : d.thrusters) {
    if (!t.position_offset.isZero(0.0) || !t.tilt_deg.isZero(0.0)) return false;
  }
  return d.mass == none.mass && d.inertia == none.inertia && d.added_mass == none.added_mass &&
         d.linear_damping == none.linear_damping && d.quadratic_damping == none.quadratic_damping &&
         d.buoyancy == none.buoyancy && d.r_G_offset.isZero(0.0) && d.r_B_offset.isZero(0.0) &&
         d.extra_linear_damping.isZero(0.0) && d.extra_added_mass.isZero(0.0);
}

Matrix6 AddedMassCouplings(const Vector6& c) {
  // (row, column) of X_wdot, X_qdot, Z_qdot, Y_pdot, Y_rdot, K_rdot in M_A (u v w p q r).
  constexpr int kAt[6][2] = {{0, 2}, {0, 4}, {2, 4}, {1, 3}, {1, 5}, {3, 5}};
  Matrix6 m = Matrix6::Zero();
  for (int k = 0; k < 6; ++k) m(kAt[k][0], kAt[k][1]) = m(kAt[k][1], kAt[k][0]) = c(k);
  return m;
}

VehicleParams Perturb(const VehicleParams& params, const VehiclePerturbation& d) {
  CheckFactor(d.mass, "mass");
  CheckFactor(d.inertia, "inertia");
  CheckFactor(d.buoyancy, "buoyancy");
  CheckFactors(d.added_mass, "added_mass");
  CheckFactors(d.linear_damping, "linear_damping");
  CheckFactors(d.quadratic_damping, "quadratic_damping");
  CheckFinite(d.r_G_offset, "cg_offset");
  CheckFinite(d.r_B_offset, "cb_offset");
  CheckFinite(d.extra_linear_damping, "extra_linear_damping");
  for (int i = 0; i < 6; ++i) {
    if (!(d.extra_linear_damping(i) <= 0.0)) {
      throw ConfigError("extra_linear_damping[" + std::to_string(i) + "]",
                        "coefficients are Fossen's X_u..N_r and must be <= 0 (dissipative); got " +
                            fmt::format("{}", d.extra_linear_damping(i)));
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(d.extra_added_mass(i))) {
      throw ConfigError(
          "extra_added_mass." + std::string(kAddedMassCouplings[i]),
          "expected a finite number, got " + fmt::format("{}", d.extra_added_mass(i)));
    }
  }

  VehicleParams p = params;
  p.mass *= d.mass;
  p.weight *= d.mass;  // W = m g
  p.inertia_G *= d.inertia;
  p.added_mass = p.added_mass.cwiseProduct(d.added_mass);
  p.linear_damping = p.linear_damping.cwiseProduct(d.linear_damping);
  // Only when given: adding +0 would turn a -0 coefficient into +0 (no perturbation, same bits).
  if (!d.extra_linear_damping.isZero(0.0)) p.linear_damping += d.extra_linear_damping;
  p.quadratic_damping = p.quadratic_damping.cwiseProduct(d.quadratic_damping);
  p.buoyancy *= d.buoyancy;
  if (!d.r_G_offset.isZero(0.0)) p.r_G += d.r_G_offset;
  if (!d.r_B_offset.isZero(0.0)) p.r_B += d.r_B_offset;
  if (!d.extra_added_mass.isZero(0.0))
    p.added_mass_off_diagonal += AddedMassCouplings(d.extra_added_mass);

  std::set<std::string> seen;
  for (size_t i = 0; i < d.thrusters.size(); ++i) {
    const ThrusterPerturbation& t = d.thrusters[i];
    const std::string key = "thrusters[" + std::to_string(i) + "]";
    if (!seen.insert(t.name).second) {
      throw ConfigError(key + ".name", "thruster '" + t.name + "' is perturbed twice");
    }
    Thruster* target = nullptr;
    for (Thruster& th : p.thrusters) {
      if (th.name == t.name) target = &th;
    }
    if (!target) {
      std::string names;
      for (const Thruster& th : p.thrusters) names += (names.empty() ? "" : ", ") + th.name;
      throw ConfigError(key + ".name",
                        "no thruster named '" + t.name + "' in the vehicle (it has " + names + ")");
    }
    CheckFinite(t.position_offset, key + ".position_offset");
    CheckFinite(t.tilt_deg, key + ".tilt_deg");
    if (!t.position_offset.isZero(0.0)) target->position += t.position_offset;
    if (!t.tilt_deg.isZero(0.0)) {
      const Vector3 tilt(Rad(t.tilt_deg.x()), Rad(t.tilt_deg.y()), Rad(t.tilt_deg.z()));
      target->direction = RotationBodyToNed(EulerTrig(tilt)) * target->direction;
    }
  }
  ValidateVehicleParams(p, VehicleRole::kPlant);
  return p;
}

}  // namespace handy
