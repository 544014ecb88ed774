#include "handy/guidance/handy_matrix.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "handy/common/error.h"
#include "handy/kinematics/kinematics.h"
#include "handy/model/stability.h"

namespace handy {
namespace {

bool On(const DofMask& h, int i) { return h(i) != 0.0; }
std::string Dof(int i) { return std::string(kDofNames[static_cast<size_t>(i)]); }
const char* AxisCoord(int k) { return k == 0 ? "e_x" : (k == 1 ? "e_y" : "e_z"); }

void CheckBinary(const DofMask& h, const char* name) {
  for (int i = 0; i < 6; ++i) {
    if (h(i) != 0.0 && h(i) != 1.0) {
      throw ConfigError(name, fmt::format("a DOF mask holds only 0 or 1, got {}", h(i)));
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

std::optional<CompensationObstacle> FindCompensationObstacle(int rot, int j, const Vector3& E) {
  const int k = LeverAxis(rot, j);
  if (k < 0) {
    return CompensationObstacle{
        DesignRule::kRule3,
        fmt::format("rule 3 (section 4.3): {} cannot compensate {}, the translation along its "
                    "own axis",
                    Dof(rot), Dof(j))};
  }
  if (E(k) == 0.0) {
    return CompensationObstacle{
        DesignRule::kRule1,
        fmt::format("rule 1 (section 4.3, full form): {} produces {} at E only through the lever "
                    "arm {}, and {} = 0 (E lies in the plane through the {} axis that kills it)",
                    Dof(rot), Dof(j), AxisCoord(k), AxisCoord(k), Dof(rot))};
  }
  return std::nullopt;
}

void CheckDesignRules(const DofMask& h_OB, const DofMask& h_E, const Vector3& E) {
  CheckBinary(h_OB, "h_OB");
  CheckBinary(h_E, "h_E");
  if (!E.allFinite()) throw ConfigError("tracking_point", "expected finite coordinates");
  if (E.isZero(0.0)) {
    throw DesignRuleError(DesignRule::kRule1, "tracking_point",
                          "rule 1 (section 4.3): the tracking point E must differ "
                          "from the body origin O_B, but E = [0, 0, 0]");
  }
  std::vector<int> missing, freed;
  for (int i = 0; i < 6; ++i) {
    const bool act = On(h_OB, i), ctl = On(h_E, i);
    if (ctl && !act && i >= 3) {
      throw DesignRuleError(DesignRule::kRule2, "h_E",
                            "rule 2 (section 4.3): only linear velocities can be compensated; " +
                                Dof(i) + " is required at E but not actuated");
    }
    if (act && !ctl && i < 3) {
      throw DesignRuleError(DesignRule::kRule2, "h_E",
                            "rule 2 (section 4.3): only angular velocities compensate; the "
                            "actuated translation " +
                                Dof(i) + " must stay controlled at E");
    }
    if (ctl && !act) missing.push_back(i);
    if (act && !ctl) freed.push_back(i);
  }
  // Every freed rotation must produce some missing translation at E, and every missing
  // translation must be produced by some freed rotation; else the first obstacle found.
  auto check = [&E](int rot, const std::vector<int>& partners, bool rotation_first) {
    std::optional<CompensationObstacle> first;
    for (int other : partners) {
      const auto o = rotation_first ? FindCompensationObstacle(rot, other, E)
                                    : FindCompensationObstacle(other, rot, E);
      if (!o) return std::optional<CompensationObstacle>();
      if (!first) first = o;
    }
    return first;
  };
  for (int rot : freed) {
    if (missing.empty()) {
      throw DesignRuleError(DesignRule::kOneRotationPerTranslation, "h_E",
                            Dof(rot) +
                                " is actuated but freed from control at E while no "
                                "translation needs compensating");
    }
    if (const auto o = check(rot, missing, true)) throw DesignRuleError(o->rule, "h_E", o->message);
  }
  for (int j : missing) {
    if (freed.empty()) {
      throw DesignRuleError(DesignRule::kRule2, "h_E",
                            Dof(j) +
                                " is required at E but not actuated, and no actuated "
                                "rotation is freed to compensate it (rule 2: a missing "
                                "translation needs an angular velocity)");
    }
    if (const auto o = check(j, freed, false)) throw DesignRuleError(o->rule, "h_E", o->message);
  }
  if (freed.size() != missing.size()) {
    throw DesignRuleError(DesignRule::kOneRotationPerTranslation, "h_E",
                          fmt::format("a solution frees exactly one actuated rotation per missing "
                                      "translation: {} freed for {} missing",
                                      freed.size(), missing.size()));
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
    throw DesignRuleError(DesignRule::kOneRotationPerTranslation, "h_E",
                          fmt::format("the exact H needs as many DOFs controlled at E ({}) as "
                                      "actuated ({})",
                                      rows.size(), cols.size()));
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  const Matrix6 T = TrackingTransform(E);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> A(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c)
      A(r, c) = T(rows[static_cast<size_t>(r)], cols[static_cast<size_t>(c)]);
  Eigen::FullPivLU<decltype(A)> lu(A);
  if (lu.rank() < n) {
    throw DesignRuleError(DesignRule::kRule1, "tracking_point",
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
  // Split at every separator, the last one included ("roll+" has an empty second name, which
  // std::getline would not report): an empty name or a name given twice is a typo.
  bool any = false;
  for (size_t begin = 0;;) {
    const size_t end = normalized.find(',', begin);
    std::string t = normalized.substr(begin, end - begin);  // to the end when end is npos
    t.erase(0, t.find_first_not_of(" \t"));
    t.erase(t.find_last_not_of(" \t") + 1);
    if (t.empty()) {
      if (normalized.find_first_not_of(" \t") == std::string::npos) break;  // all blank
      throw ConfigError(key, "an empty DOF name in '" + list + "'");
    }
    int idx = -1;
    for (int i = 0; i < 6; ++i)
      if (t == kDofNames[static_cast<size_t>(i)]) idx = i;
    if (idx < 0) {
      throw ConfigError(key,
                        "unknown DOF '" + t + "'; expected surge, sway, heave, roll, pitch or yaw");
    }
    if (h(idx) != 0.0) throw ConfigError(key, "'" + t + "' given twice in '" + list + "'");
    h(idx) = 1.0;
    any = true;
    if (end == std::string::npos) break;
    begin = end + 1;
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

namespace handy {

std::string SolutionName(const DofMask& freed) {
  std::string s;
  for (int i : {kYaw, kPitch, kRoll}) {
    if (freed(i) != 0.0) s += (s.empty() ? "" : "+") + std::string(kDofNames[i]);
  }
  return s.empty() ? "none" : s;
}

DofMask ParseSolutionName(const std::string& name, const std::string& key) {
  if (name == "none") return DofMask::Zero();
  DofMask freed;
  try {
    freed = ParseDofList(name, key);
  } catch (const ConfigError& e) {
    throw ConfigError(key, fmt::format("{}, or none; got '{}'", e.message(), name));
  }
  if (freed.head<3>().any()) {  // a solution frees rotations only (paper section 4)
    throw ConfigError(key, fmt::format("expected rotations (roll, yaw, pitch, or a '+'-joined "
                                       "set) or none, got '{}'",
                                       name));
  }
  return freed;
}

}  // namespace handy
