// A plant that differs from the controller's model: the controller's vehicle with its
// parameters scaled, offset, tilted and given terms the controller does not know. Applied once,
// when the scenario is built (the result is an ordinary VehicleParams, validated as a vehicle
// file is); the step is unaffected.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "handy/common/field.h"
#include "handy/common/types.h"
#include "handy/model/vehicle_model.h"

namespace handy {

/// One thruster's mounting error.
struct ThrusterPerturbation {
  std::string name;                           ///< the thruster's name in the vehicle
  Vector3 position_offset = Vector3::Zero();  ///< [m] added to its position (body frame)
  /// [deg] rotation of its direction about the body x, y, z axes, applied as
  /// R_z(c) R_y(b) R_x(a) (the zyx convention of Fossen 2021, eq. 2.18).
  Vector3 tilt_deg = Vector3::Zero();
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, kRequired);
    a->Visit("position_offset", &position_offset, Finite("m"));
    a->Visit("tilt_deg", &tilt_deg, Finite("deg"));
  }
};

/// The off-diagonal added-mass derivatives of a vehicle symmetric about its xz plane (Fossen
/// 2021, eq. 6.42 with port-starboard symmetry), each entering M_A at both (i, j) and (j, i).
inline constexpr std::array<std::string_view, 6> kAddedMassCouplings = {
    "X_wdot", "X_qdot", "Z_qdot", "Y_pdot", "Y_rdot", "K_rdot"};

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
  /// linear damping, and off-diagonal added mass (kAddedMassCouplings: X_wdot, X_qdot, Z_qdot,
  /// Y_pdot, Y_rdot, K_rdot [kg, kg m, kg m, kg m, kg m, kg m^2], Fossen's sign) added to the
  /// vehicle's.
  Vector6 extra_linear_damping = Vector6::Zero();
  Vector6 extra_added_mass = Vector6::Zero();

  /// The keys of `plant.perturb` (docs/configuration.md).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("mass", &mass, Positive(""));
    a->Visit("inertia", &inertia, Positive(""));
    a->Visit("added_mass", &added_mass, NonNegative("").OneForAll());
    a->Visit("linear_damping", &linear_damping, NonNegative("").OneForAll());
    a->Visit("quadratic_damping", &quadratic_damping, NonNegative("").OneForAll());
    a->Visit("buoyancy", &buoyancy, Positive(""));
    a->Visit("cg_offset", &r_G_offset, Finite("m"));
    a->Visit("cb_offset", &r_B_offset, Finite("m"));
    a->Visit("thrusters", &thrusters, ListSize{0, 16});
    a->Visit("extra_linear_damping", &extra_linear_damping, NonPositive(""));
    a->Visit("extra_added_mass", &extra_added_mass,
             Components<6>{kAddedMassCouplings, {"kg", "kg m", "kg m", "kg m", "kg m", "kg m^2"}});
  }
};

/// The perturbation changes nothing (every factor 1, every offset, tilt and extra term 0).
bool IsIdentity(const VehiclePerturbation& perturbation);

/// The off-diagonal added-mass matrix of the six couplings (symmetric, zero diagonal).
Matrix6 AddedMassCouplings(const Vector6& couplings);

/// The perturbed parameters. Throws ConfigError naming the perturbation's key ("mass",
/// "added_mass", "thrusters[i].name", "extra_linear_damping", ...) for a factor that is not
/// finite or not > 0 (mass, inertia, buoyancy: > 0; the per-DOF factors: >= 0), an offset or
/// tilt not finite, an unknown or repeated thruster, extra linear damping > 0; the result is
/// then checked by ValidateVehicleParams as a plant's (VehicleRole::kPlant; e.g. an M that is no
/// longer positive definite), whose key it keeps.
VehicleParams Perturb(const VehicleParams& params, const VehiclePerturbation& perturbation);

}  // namespace handy
