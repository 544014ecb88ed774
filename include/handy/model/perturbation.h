// A plant that differs from the controller's model: the controller's vehicle with its
// parameters scaled, offset, tilted and given terms the controller does not know. Applied once,
// when the scenario is built (the result is an ordinary VehicleParams, validated as a vehicle
// file is); the step is unaffected.
#pragma once

#include <string>
#include <vector>

#include "handy/common/types.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// One thruster's mounting error.
struct ThrusterPerturbation {
  std::string name;                           ///< the thruster's name in the vehicle
  Vector3 position_offset = Vector3::Zero();  ///< [m] added to its position (body frame)
  /// [rad] rotation of its direction about the body x, y, z axes, applied as
  /// R_z(c) R_y(b) R_x(a) (the zyx convention of Fossen 2021, eq. 2.18).
  Vector3 tilt = Vector3::Zero();
};

/// Factors multiply, offsets add; the defaults change nothing (Perturb returns its input).
struct VehiclePerturbation {
  double mass = 1.0;                            ///< factor on the mass (and the weight W = m g)
  double inertia = 1.0;                         ///< factor on the inertia about the CG
  Vector6 added_mass = Vector6::Ones();         ///< factors on X_udot..N_rdot
  Vector6 linear_damping = Vector6::Ones();     ///< factors on X_u..N_r
  Vector6 quadratic_damping = Vector6::Ones();  ///< factors on X_uu..N_rr
  double buoyancy = 1.0;                        ///< factor on the buoyancy B
  Vector3 r_G_offset = Vector3::Zero();         ///< [m] added to the CG
  Vector3 r_B_offset = Vector3::Zero();         ///< [m] added to the CB
  std::vector<ThrusterPerturbation> thrusters;
  /// Terms the controller does not know: linear damping X_u..N_r (<= 0) added to the (scaled)
  /// linear damping, and off-diagonal added mass (symmetric, zero diagonal; Fossen 2021,
  /// eq. 6.42) added to the vehicle's.
  Vector6 extra_linear_damping = Vector6::Zero();
  Matrix6 extra_added_mass = Matrix6::Zero();
};

/// The perturbed parameters. Throws ConfigError naming the perturbation's key ("mass",
/// "added_mass", "thrusters[i].name", "extra_linear_damping", ...) for a factor that is not
/// finite or not > 0 (mass, inertia, buoyancy: > 0; the per-DOF factors: >= 0), an offset or
/// tilt not finite, an unknown or repeated thruster, extra linear damping > 0; the result is
/// then checked by ValidateVehicleParams as a plant's (VehicleRole::kPlant; e.g. an M that is no
/// longer positive definite), whose key it keeps.
VehicleParams Perturb(const VehicleParams& params, const VehiclePerturbation& perturbation);

}  // namespace handy
