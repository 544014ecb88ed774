// Actuation analysis of a thruster configuration matrix B (paper section 2.4, eqs. 8-10):
// which DOFs B commands independently, which only in a fixed combination, and which not at all.
//
// A DOF k is actuated independently when the unit wrench e_k lies in range(B) (h_OB of eq. 23,
// ActuatedDofs). Because every such e_k is in range(B), range(B) splits into span{e_k : k
// independent} plus its intersection with the remaining DOFs; a basis of that intersection,
// in reduced row-echelon form, gives the fixed combinations ("heave and roll only together:
// K = -0.2 Z"). The Handy-matrix method works with 0/1 actuation per DOF, so it treats a DOF
// that appears only in a combination as not actuated.
#pragma once

#include <string>
#include <vector>

#include "handy/common/types.h"

namespace handy {

/// One fixed combination of wrench components that B can produce but not separately.
struct WrenchCombination {
  /// Coefficients on the six wrench components X, Y, Z, K, M, N (zero on independent DOFs);
  /// reduced row-echelon form: 1 on the pivot, 0 on the other combinations' pivots.
  Vector6 coefficients = Vector6::Zero();
  int pivot = -1;  ///< the DOF whose value parametrises this combination
  /// "heave and roll only together: K = -0.2 Z" (units N m per N, etc.).
  std::string description;
};

struct ActuationAnalysis {
  int num_thrusters = 0;
  int rank = 0;                           ///< rank of B
  DofMask independent = DofMask::Zero();  ///< h_OB: e_k in range(B)
  DofMask coupled = DofMask::Zero();      ///< produced only in a fixed combination
  DofMask unactuated = DofMask::Zero();   ///< never produced (row of range(B) is zero)
  std::vector<WrenchCombination> combinations;

  /// Human-readable report, several lines: rank, independent, combinations, unactuated.
  std::string Report() const;
};

/// Analyses B (6 x n); tol is the absolute tolerance of ActuatedDofs and of the elimination.
ActuationAnalysis AnalyzeActuation(const ConfigMatrix& B, double tol = 1e-9);

/// Wrench component symbol for a DOF: X, Y, Z, K, M, N (Fossen's notation).
const char* WrenchSymbol(int dof) noexcept;

}  // namespace handy
