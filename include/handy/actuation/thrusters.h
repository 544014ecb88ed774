// Thrusters and the thruster configuration matrix B (paper section 2.4, eqs. 9-11).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "handy/common/types.h"

namespace handy {

/// One fixed thruster: a force of magnitude u along `direction`, applied at `position`.
/// The allocation commands a force; the plant's thruster produces it through its response
/// (time_constant, rate_limit, dead_band: actuation/thruster_dynamics.h). The controllers use
/// only the geometry and the limits.
struct Thruster {
  std::string name;
  Vector3 position = Vector3::Zero();    ///< [m] point of application in the body frame
  Vector3 direction = Vector3::UnitX();  ///< unit thrust direction in the body frame
  double min_force = -std::numeric_limits<double>::infinity();  ///< [N]
  double max_force = std::numeric_limits<double>::infinity();   ///< [N]
  /// [s] first-order lag of the force towards the command, F_dot = (u - F) / T; 0: instant.
  double time_constant = 0.0;
  /// [N/s] largest |F_dot|; infinity: none.
  double rate_limit = std::numeric_limits<double>::infinity();
  /// [N] a command with |u| below it gives no force; 0: none.
  double dead_band = 0.0;

  bool limited() const noexcept {
    return min_force > -std::numeric_limits<double>::infinity() ||
           max_force < std::numeric_limits<double>::infinity();
  }
  /// The force differs from the command (lag, rate limit or dead band).
  bool has_dynamics() const noexcept {
    return time_constant != 0.0 || rate_limit != std::numeric_limits<double>::infinity() ||
           dead_band != 0.0;
  }
};

/// Column k of B is [d_k; r_k x d_k] (docs/conventions.md section 3); RSM gives eq. (10).
ConfigMatrix ConfigurationMatrix(const std::vector<Thruster>& thrusters);

/// Moore-Penrose pseudo-inverse B⁺ (paper eq. 11); allocation-free.
AllocationMatrix PseudoInverse(const ConfigMatrix& B) noexcept;

/// DOFs that B can command independently: DOF k is actuated when the unit wrench e_k lies in
/// the range of B (|B B⁺ e_k - e_k| small). This is h_OB of paper eq. (23).
DofMask ActuatedDofs(const ConfigMatrix& B, double tol = 1e-9);

}  // namespace handy
