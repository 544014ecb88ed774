#include "handy/actuation/actuation_analysis.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "handy/actuation/thrusters.h"
#include "handy/common/text.h"

namespace handy {
namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::string DofName(int k) { return std::string(kDofNames[static_cast<size_t>(k)]); }

// Reduced row-echelon form of the rows of A (in place); returns the pivot column of each
// non-zero row, rows beyond them are zeroed. Partial pivoting with an absolute tolerance.
std::vector<int> ReducedRowEchelon(Eigen::MatrixXd* A, double tol) {
  std::vector<int> pivots;
  Eigen::Index row = 0;
  for (Eigen::Index col = 0; col < A->cols() && row < A->rows(); ++col) {
    Eigen::Index best = row;
    for (Eigen::Index r = row + 1; r < A->rows(); ++r) {
      if (std::abs((*A)(r, col)) > std::abs((*A)(best, col))) best = r;
    }
    if (std::abs((*A)(best, col)) <= tol) continue;
    A->row(row).swap(A->row(best));
    A->row(row) /= (*A)(row, col);
    for (Eigen::Index r = 0; r < A->rows(); ++r) {
      if (r != row) A->row(r) -= (*A)(r, col) * A->row(row);
    }
    pivots.push_back(static_cast<int>(col));
    ++row;
  }
  for (Eigen::Index r = row; r < A->rows(); ++r) A->row(r).setZero();
  return pivots;
}

}  // namespace

const char* WrenchSymbol(int dof) noexcept {
  static constexpr const char* kSymbols[6] = {"X", "Y", "Z", "K", "M", "N"};
  return (dof >= 0 && dof < 6) ? kSymbols[dof] : "?";
}

ActuationAnalysis AnalyzeActuation(const ConfigMatrix& B, double tol) {
  ActuationAnalysis a;
  a.num_thrusters = static_cast<int>(B.cols());
  if (B.cols() == 0) {
    a.unactuated.setOnes();
    return a;
  }
  // Orthonormal basis of range(B) from B Bᵀ (fixed size; see PseudoInverse for why not SVD).
  const Matrix6 BBt = B * B.transpose();
  Eigen::SelfAdjointEigenSolver<Matrix6> es(BBt);
  const double lambda_max = std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff());
  std::vector<Vector6> basis;
  for (int i = 0; i < 6; ++i) {
    if (es.eigenvalues()(i) > 1e-12 * lambda_max)  // as PseudoInverse
      basis.push_back(es.eigenvectors().col(i));
  }
  a.rank = static_cast<int>(basis.size());
  a.independent = ActuatedDofs(B, tol);  // the h_OB the controller uses

  // range(B) restricted to the DOFs that are not independent, as rows.
  Eigen::MatrixXd R(static_cast<Eigen::Index>(basis.size()), 6);
  for (size_t i = 0; i < basis.size(); ++i) {
    Vector6 v = basis[i];
    for (int k = 0; k < 6; ++k) {
      if (a.independent(k) != 0.0) v(k) = 0.0;
    }
    R.row(static_cast<Eigen::Index>(i)) = v.transpose();
  }
  const std::vector<int> pivots = ReducedRowEchelon(&R, tol);
  for (size_t i = 0; i < pivots.size(); ++i) {
    WrenchCombination c;
    c.pivot = pivots[i];
    for (int k = 0; k < 6; ++k) {
      const double v = R(static_cast<Eigen::Index>(i), k);
      c.coefficients(k) = std::abs(v) > tol ? v : 0.0;
    }
    std::vector<std::string> names, relations;
    for (int k = 0; k < 6; ++k) {
      if (c.coefficients(k) == 0.0) continue;
      names.push_back(DofName(k));
      if (k != c.pivot) {
        relations.push_back(std::string(WrenchSymbol(k)) + " = " + Number(c.coefficients(k)) + " " +
                            WrenchSymbol(c.pivot));
      }
    }
    c.description = relations.empty() ? DofName(c.pivot) + " independently"
                                      : JoinAnd(names) + " only together: " + JoinAnd(relations);
    a.combinations.push_back(c);
  }
  for (int k = 0; k < 6; ++k) {
    if (a.independent(k) != 0.0) continue;
    bool appears = false;
    for (const auto& c : a.combinations) appears = appears || c.coefficients(k) != 0.0;
    (appears ? a.coupled : a.unactuated)(k) = 1.0;
  }
  return a;
}

std::string ActuationAnalysis::Report() const {
  auto list = [](const DofMask& m) {
    std::vector<std::string> names;
    for (int k = 0; k < 6; ++k) {
      if (m(k) != 0.0) names.push_back(DofName(k));
    }
    return names.empty() ? std::string("none") : JoinAnd(names);
  };
  std::string s;
  s +=
      "thrusters: " + std::to_string(num_thrusters) + ", rank of B: " + std::to_string(rank) + "\n";
  s += "actuated independently (h_OB): " + list(independent) + "\n";
  if (!combinations.empty()) {
    s += "actuated only in fixed combination: " + list(coupled) + "\n";
    for (const auto& c : combinations) s += "  - " + c.description + "\n";
    s += "  the Handy-matrix method needs each DOF actuated on its own (h_OB is 0/1), so it "
         "treats these as not actuated and cannot use them to compensate\n";
  }
  s += "not actuated: " + list(unactuated) + "\n";
  return s;
}

}  // namespace handy
