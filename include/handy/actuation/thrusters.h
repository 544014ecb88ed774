// Thrusters and the thruster configuration matrix B (paper section 2.4, eqs. 9-11).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "handy/common/types.h"

namespace handy {

/// One fixed thruster: a force of magnitude u along `direction`, applied at `position`.
struct Thruster {
  std::string name;
  Vector3 position = Vector3::Zero();    ///< [m] point of application in the body frame
  Vector3 direction = Vector3::UnitX();  ///< unit thrust direction in the body frame
  double min_force = -std::numeric_limits<double>::infinity();  ///< [N]
  double max_force = std::numeric_limits<double>::infinity();   ///< [N]
  bool limited() const noexcept {
    return min_force > -std::numeric_limits<double>::infinity() ||
           max_force < std::numeric_limits<double>::infinity();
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
