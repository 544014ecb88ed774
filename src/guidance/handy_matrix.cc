#include "handy/guidance/handy_matrix.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "handy/common/error.h"
#include "handy/kinematics/kinematics.h"

namespace handy {
namespace {

bool On(const DofMask& h, int i) { return h(i) != 0.0; }
std::string Dof(int i) { return std::string(kDofNames[static_cast<size_t>(i)]); }
const char* AxisCoord(int k) { return k == 0 ? "e_x" : (k == 1 ? "e_y" : "e_z"); }

void CheckBinary(const DofMask& h, const char* name) {
  for (int i = 0; i < 6; ++i) {
    if (h(i) != 0.0 && h(i) != 1.0) {
      throw ConfigError(name, "a DOF mask holds only 0 or 1, got " + std::to_string(h(i)));
    }
  }
}

}  // namespace

Matrix6 HandyMatrixAlgorithm1(const DofMask& h_OB, const DofMask& h_E, const Vector3& E) noexcept {
  Matrix6 H = Matrix6(h_OB.asDiagonal());
  Vector3 eps = Vector3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (E(k) != 0.0) eps(k) = 1.0 / E(k);
  }
  const Matrix3 Sigma = Skew(eps);  // eq. (24) as shown (docs/conventions.md section 1)
  for (int i = 3; i < 6; ++i) {     // rotations (1-based 4..6)
    if (On(h_OB, i) && !On(h_E, i)) {
      for (int j = 0; j < 3; ++j) {
        if (On(h_E, j) && !On(h_OB, j) && j != i - 3) H(i, j) = Sigma(i - 3, j);
      }
    }
  }
  return H;
}

void CheckDesignRules(const DofMask& h_OB, const DofMask& h_E, const Vector3& E) {
  CheckBinary(h_OB, "h_OB");
  CheckBinary(h_E, "h_E");
  if (!E.allFinite()) throw ConfigError("tracking_point", "expected finite coordinates");
  if (E.isZero(0.0)) {
    throw ConfigError("tracking_point",
                      "rule 1 (section 4.3): the tracking point E must differ "
                      "from the body origin O_B, but E = [0, 0, 0]");
  }
  std::vector<int> missing, freed;
  for (int i = 0; i < 6; ++i) {
    const bool act = On(h_OB, i), ctl = On(h_E, i);
    if (ctl && !act && i >= 3) {
      throw ConfigError("h_E", "rule 2 (section 4.3): only linear velocities can be compensated; " +
                                   Dof(i) + " is required at E but not actuated");
    }
    if (act && !ctl && i < 3) {
      throw ConfigError("h_E",
                        "rule 2 (section 4.3): only angular velocities compensate; the "
                        "actuated translation " +
                            Dof(i) + " must stay controlled at E");
    }
    if (ctl && !act) missing.push_back(i);
    if (act && !ctl) freed.push_back(i);
  }
  // Which freed rotation can produce which missing translation at E.
  auto reason = [&](int rot, int j) -> std::string {
    const int a = rot - 3;
    if (j == a) {
      return "rule 3 (section 4.3): " + Dof(j) + " cannot be compensated by " + Dof(rot) +
             ", the rotation about the same axis";
    }
    const int k = 3 - a - j;
    if (E(k) == 0.0) {
      return std::string("rule 1 (section 4.3, full form): ") + Dof(rot) + " produces " + Dof(j) +
             " at E only through the lever arm " + AxisCoord(k) + ", and " + AxisCoord(k) +
             " = 0 (E lies in the plane through the " + Dof(rot) + " axis that kills it)";
    }
    return {};
  };
  for (int rot : freed) {
    std::string why;
    bool ok = false;
    for (int j : missing) {
      const std::string r = reason(rot, j);
      if (r.empty())
        ok = true;
      else if (why.empty())
        why = r;
    }
    if (!ok) {
      if (missing.empty()) {
        throw ConfigError("h_E", Dof(rot) +
                                     " is actuated but freed from control at E while no "
                                     "translation needs compensating");
      }
      throw ConfigError("h_E", why);
    }
  }
  for (int j : missing) {
    std::string why;
    bool ok = false;
    for (int rot : freed) {
      const std::string r = reason(rot, j);
      if (r.empty())
        ok = true;
      else if (why.empty())
        why = r;
    }
    if (!ok) {
      if (freed.empty()) {
        throw ConfigError("h_E", Dof(j) +
                                     " is required at E but not actuated, and no actuated "
                                     "rotation is freed to compensate it (rule 2: a missing "
                                     "translation needs an angular velocity)");
      }
      throw ConfigError("h_E", why);
    }
  }
  if (freed.size() != missing.size()) {
    throw ConfigError("h_E",
                      "a solution frees exactly one actuated rotation per missing "
                      "translation: " +
                          std::to_string(freed.size()) + " freed for " +
                          std::to_string(missing.size()) + " missing");
  }
}

Matrix6 HandyMatrix(const DofMask& h_OB, const DofMask& h_E, const Vector3& E) {
  CheckDesignRules(h_OB, h_E, E);
  return HandyMatrixAlgorithm1(h_OB, h_E, E);
}

Matrix6 ExactHandyMatrix(const DofMask& h_OB, const DofMask& h_E, const Vector3& E) {
  std::vector<int> rows, cols;
  for (int i = 0; i < 6; ++i) {
    if (On(h_E, i)) rows.push_back(i);
    if (On(h_OB, i)) cols.push_back(i);
  }
  if (rows.size() != cols.size()) {
    throw ConfigError("h_E", "the exact H needs as many DOFs controlled at E (" +
                                 std::to_string(rows.size()) + ") as actuated (" +
                                 std::to_string(cols.size()) + ")");
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  const Matrix6 T = TrackingTransform(E);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> A(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c)
      A(r, c) = T(rows[static_cast<size_t>(r)], cols[static_cast<size_t>(c)]);
  Eigen::FullPivLU<decltype(A)> lu(A);
  if (lu.rank() < n) {
    throw ConfigError("tracking_point",
                      "rule 1: the actuated DOFs cannot produce the DOFs "
                      "controlled at E from this tracking point (the restricted "
                      "T is singular)");
  }
  const auto A_inv = lu.inverse();
  Matrix6 G = Matrix6::Zero();  // nu_c = G nu~_E
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index r = 0; r < n; ++r)
      G(cols[static_cast<size_t>(c)], rows[static_cast<size_t>(r)]) = A_inv(c, r);
  Matrix6 H = G * T;
  for (int k = 3; k < 6; ++k) {
    if (!On(h_E, k)) {
      H.col(k).setZero();
      H(k, k) = h_OB(k);
    }
  }
  return H;
}

DofMask ControlledAtE(const DofMask& task, const DofMask& h_OB, const DofMask& freed) {
  DofMask h = DofMask::Zero();
  for (int i = 0; i < 6; ++i) h(i) = (On(task, i) || On(h_OB, i)) && !On(freed, i) ? 1.0 : 0.0;
  return h;
}

DofMask ParseDofList(const std::string& list, const std::string& key) {
  // Accept "surge,sway,heave,yaw" and "yaw+pitch".
  std::string normalized = list;
  for (char& ch : normalized)
    if (ch == '+') ch = ',';
  DofMask h = DofMask::Zero();
  std::stringstream ss(normalized);
  std::string t;
  bool any = false;
  while (std::getline(ss, t, ',')) {
    t.erase(0, t.find_first_not_of(" \t"));
    t.erase(t.find_last_not_of(" \t") + 1);
    if (t.empty()) continue;
    int idx = -1;
    for (int i = 0; i < 6; ++i)
      if (t == kDofNames[static_cast<size_t>(i)]) idx = i;
    if (idx < 0) {
      throw ConfigError(key,
                        "unknown DOF '" + t + "'; expected surge, sway, heave, roll, pitch or yaw");
    }
    h(idx) = 1.0;
    any = true;
  }
  if (!any) throw ConfigError(key, "expected a list of DOFs such as surge,sway,heave,yaw");
  return h;
}

std::string DofListString(const DofMask& mask) {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    if (mask(i) != 0.0) {
      if (!s.empty()) s += ", ";
      s += kDofNames[static_cast<size_t>(i)];
    }
  }
  return s.empty() ? "none" : s;
}

}  // namespace handy
