#include "handy/guidance/solutions.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "handy/common/error.h"
#include "handy/common/text.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/kinematics/kinematics.h"
#include "handy/model/stability.h"

namespace handy {
namespace {

bool On(const DofMask& h, int i) { return h(i) != 0.0; }
std::string Dof(int i) { return std::string(kDofNames[static_cast<size_t>(i)]); }
const char* Coord(int k) { return k == 0 ? "e_x" : (k == 1 ? "e_y" : "e_z"); }

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::string MaskNames(const DofMask& m) { return DofListString(m); }

std::string MatrixRows(const Matrix6& H, const char* indent) {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    s += indent;
    s += "[";
    for (int j = 0; j < 6; ++j) {
      char buf[24];
      const double v = std::abs(H(i, j)) < 1e-14 ? 0.0 : H(i, j);
      std::snprintf(buf, sizeof(buf), "%8.4g", v);
      s += buf;
      if (j < 5) s += ",";
    }
    s += " ]\n";
  }
  return s;
}

void CheckMask(const DofMask& h, const char* key) {
  for (int i = 0; i < 6; ++i) {
    if (h(i) != 0.0 && h(i) != 1.0) {
      throw ConfigError(key, "a DOF mask holds only 0 or 1, got " + Number(h(i)));
    }
  }
}

// Why rotation `rot` cannot compensate translation `j` (empty when it can): rules 3 and 1,
// as the checker has them (FindCompensationObstacle).
std::string PairObstacle(int rot, int j, const Vector3& E) {
  const auto o = FindCompensationObstacle(rot, j, E);
  return o ? Dof(rot) + ": " + o->message : std::string();
}

// [S(E)]_(rows, cols): the velocity at E along the missing translations per unit rate of the
// freed rotations (paper eq. 4-6, S(E) nu2 = nu2 x E).
double JointDeterminant(const std::vector<int>& missing, const std::vector<int>& freed,
                        const Vector3& E) {
  const Matrix3 S = PaperS(E);
  const auto n = static_cast<Eigen::Index>(missing.size());
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c)
      A(r, c) = S(missing[static_cast<size_t>(r)], freed[static_cast<size_t>(c)] - 3);
  return n == 0 ? 1.0 : A.determinant();
}

Solution BuildSolution(const DofMask& h_OB, const DofMask& task, const Vector3& E,
                       const std::vector<CompensationPair>& pairs, double min_lever) {
  Solution s;
  s.pairs = pairs;
  std::sort(s.pairs.begin(), s.pairs.end(),
            [](const CompensationPair& a, const CompensationPair& b) {
              return a.translation < b.translation;
            });
  for (const auto& p : s.pairs) s.freed(p.rotation) = 1.0;
  s.h_E = ControlledAtE(task, h_OB, s.freed);
  s.H_algorithm1 = HandyMatrixAlgorithm1(h_OB, s.h_E, E);
  s.H_exact = ExactHandyMatrix(h_OB, s.h_E, E);
  const Matrix6 Ti_mask = TrackingTransformInverse(E) * Matrix6(s.h_E.asDiagonal());
  const Matrix6 P_alg = s.H_algorithm1 * Ti_mask, P_exact = s.H_exact * Ti_mask;
  const double scale = std::max(1.0, P_exact.cwiseAbs().maxCoeff());
  s.algorithm1_exact = (P_alg - P_exact).cwiseAbs().maxCoeff() <= 1e-12 * scale;
  for (int i = 0; i < 6; ++i) {
    s.task_given_up(i) = On(task, i) && !On(s.h_E, i) ? 1.0 : 0.0;
  }
  s.control_given_up = s.freed;
  // Where Algorithm 1 goes wrong: a freed rotation that also moves E along another controlled
  // translation (S(E) nu2 = nu2 x E).
  const Matrix3 S = PaperS(E);
  for (const auto& p : s.pairs) {
    for (int i = 0; i < 3; ++i) {
      if (i == p.translation || !On(s.h_E, i) || S(i, p.rotation - 3) == 0.0) continue;
      static constexpr const char* kRate[3] = {"p", "q", "r"};
      s.cross_terms.push_back(Number(S(i, p.rotation - 3)) + " " + kRate[p.rotation - 3] +
                              "_c in the " + Dof(i) + " of E");
    }
  }
  for (const auto& p : s.pairs) {
    if (auto w = LeverArmWarning(E, p.rotation, p.translation, min_lever)) s.warnings.push_back(*w);
  }
  return s;
}

}  // namespace

std::string Solution::Name() const { return SolutionName(freed); }

std::string Solution::Describe() const {
  std::string s = "solution '" + Name() + "':";
  std::vector<std::string> how;
  for (const auto& p : pairs) {
    how.push_back(Dof(p.translation) + " by " + Dof(p.rotation) + " (lever " + Coord(p.lever_axis) +
                  " = " + Number(p.lever) + " m)");
  }
  s += " " + JoinAnd(how) + "\n";
  s += "  h_E (controlled at E): " + MaskNames(h_E) + "\n";
  s += "  task DOFs given up: " + MaskNames(task_given_up) +
       "; control given up: " + MaskNames(control_given_up) + "\n";
  if (algorithm1_exact) {
    s += "  Algorithm 1 is exact here (its H equals the exact H on every input)\n";
  } else {
    s += "  Algorithm 1 is NOT exact here (cross terms: ";
    for (size_t i = 0; i < cross_terms.size(); ++i) s += (i ? ", " : "") + cross_terms[i];
    s += "): use exact_H: true\n";
  }
  s += "  H (Algorithm 1):\n" + MatrixRows(H_algorithm1, "    ");
  if (!algorithm1_exact) s += "  H (exact):\n" + MatrixRows(H_exact, "    ");
  for (const auto& w : warnings) s += "  warning: " + w + "\n";
  return s;
}

std::string SolutionSet::Report() const {
  std::string s;
  s += "task at E: " + MaskNames(task) + "; E = [" + Number(E.x()) + ", " + Number(E.y()) + ", " +
       Number(E.z()) + "] m\n";
  s += "actuated at O_B (h_OB): " + MaskNames(h_OB) + "\n";
  for (const auto& n : notes) s += "note: " + n + "\n";
  if (no_compensation_needed) {
    s += "fully actuated for this task, no compensation needed (H = diag(h_OB))\n";
    return s;
  }
  s += "missing translations: " + MaskNames(missing) + "\n";
  if (solutions.empty()) {
    s += "no valid solution:\n";
    for (const auto& r : reasons) s += "  - " + r + "\n";
    return s;
  }
  s += std::to_string(solutions.size()) + " solution" + (solutions.size() > 1 ? "s" : "") + ":\n";
  for (const auto& sol : solutions) s += sol.Describe();
  return s;
}

SolutionSet EnumerateSolutions(const DofMask& h_OB, const DofMask& task, const Vector3& E,
                               double min_lever) {
  CheckMask(h_OB, "h_OB");
  CheckMask(task, "task");  // the caller adds its section (the builder: controller.)
  if (!E.allFinite()) throw ConfigError("tracking_point", "expected finite coordinates");
  SolutionSet set;
  set.h_OB = h_OB;
  set.task = task;
  set.E = E;
  std::vector<int> missing, rotations;
  for (int i = 0; i < 6; ++i) {
    if (i < 3 && On(task, i) && !On(h_OB, i)) missing.push_back(i);
    if (i >= 3 && On(h_OB, i)) rotations.push_back(i);
    if (i >= 3 && On(task, i) && !On(h_OB, i)) {
      set.reasons.push_back("rule 2: " + Dof(i) +
                            " is required at E but not actuated, and only "
                            "translations can be compensated");
    }
  }
  for (int j : missing) set.missing(j) = 1.0;
  if (!set.reasons.empty()) return set;
  if (missing.empty()) {
    set.no_compensation_needed = true;
    return set;
  }
  if (E.isZero(0.0)) {
    set.reasons.push_back("rule 1: the tracking point E must differ from the body origin O_B");
    return set;
  }
  // Per missing translation, which actuated rotations could produce it (rules 1 and 3).
  for (int j : missing) {
    std::vector<std::string> why;
    bool any = false;
    for (int rot : rotations) {
      const std::string o = PairObstacle(rot, j, E);
      if (o.empty())
        any = true;
      else
        why.push_back(o);
    }
    if (any) continue;
    if (rotations.empty()) {
      set.reasons.push_back(Dof(j) +
                            " is missing and no rotation is actuated (rule 2: a missing "
                            "translation needs an actuated angular velocity)");
    } else {
      std::string r = Dof(j) + " cannot be compensated by any actuated rotation: ";
      for (size_t i = 0; i < why.size(); ++i) r += (i ? "; " : "") + why[i];
      for (int rot = 3; rot < 6; ++rot) {
        if (!On(h_OB, rot)) r += "; " + Dof(rot) + ": not actuated (rule 2)";
      }
      set.reasons.push_back(r);
    }
  }
  if (!set.reasons.empty()) return set;
  if (missing.size() > rotations.size()) {
    std::vector<std::string> names;
    for (int j : missing) names.push_back(Dof(j));
    set.reasons.push_back("a solution frees one actuated rotation per missing translation: " +
                          std::to_string(missing.size()) + " missing (" + JoinAnd(names) +
                          ") but only " + std::to_string(rotations.size()) + " actuated rotation" +
                          (rotations.size() == 1 ? "" : "s"));
    return set;
  }
  // Every subset of |missing| actuated rotations, every one-to-one assignment of it.
  const size_t m = missing.size();
  std::vector<std::string> failures;
  for (unsigned bits = 0; bits < (1u << rotations.size()); ++bits) {
    if (static_cast<size_t>(__builtin_popcount(bits)) != m) continue;
    std::vector<int> freed;
    for (size_t i = 0; i < rotations.size(); ++i) {
      if (bits & (1u << i)) freed.push_back(rotations[i]);
    }
    std::vector<int> perm = freed;
    std::sort(perm.begin(), perm.end());
    std::vector<CompensationPair> valid;
    do {
      std::vector<CompensationPair> pairs;
      bool ok = true;
      for (size_t i = 0; i < m && ok; ++i) {
        ok = PairObstacle(perm[i], missing[i], E).empty();
        if (ok) {
          const int k = LeverAxis(perm[i], missing[i]);
          pairs.push_back({perm[i], missing[i], k, E(k)});
        }
      }
      if (ok) {
        valid = pairs;
        break;
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    std::vector<std::string> fnames;
    for (int r : freed) fnames.push_back(Dof(r));
    if (valid.empty()) {
      failures.push_back("freeing " + JoinAnd(fnames) +
                         ": no one-to-one assignment to the "
                         "missing translations passes rules 1 and 3");
      continue;
    }
    if (std::abs(JointDeterminant(missing, freed, E)) < 1e-12 * std::max(1.0, E.squaredNorm())) {
      failures.push_back("freeing " + JoinAnd(fnames) +
                         ": rule 1 in full: the rotations cannot "
                         "produce the missing translations independently ([S(E)] restricted to "
                         "them is singular; omega x E is always perpendicular to E)");
      continue;
    }
    set.solutions.push_back(BuildSolution(h_OB, task, E, valid, min_lever));
  }
  if (set.solutions.empty()) set.reasons = failures;
  std::stable_sort(set.solutions.begin(), set.solutions.end(),
                   [](const Solution& a, const Solution& b) {
                     if (a.task_given_up.sum() != b.task_given_up.sum()) {
                       return a.task_given_up.sum() < b.task_given_up.sum();
                     }
                     return a.algorithm1_exact && !b.algorithm1_exact;
                   });
  return set;
}

SolutionSet EnumerateSolutions(const ActuationAnalysis& analysis, const DofMask& task,
                               const Vector3& E, double min_lever) {
  SolutionSet set = EnumerateSolutions(analysis.independent, task, E, min_lever);
  for (const auto& c : analysis.combinations) {
    bool touches_task = false;
    for (int k = 0; k < 6; ++k)
      touches_task = touches_task || (c.coefficients(k) != 0.0 && On(task, k));
    if (!touches_task) continue;
    set.notes.push_back(c.description +
                        ": the Handy-matrix method does not apply to this "
                        "coupled set (h_OB is 0/1 per DOF), so it counts them as not actuated");
  }
  return set;
}

std::vector<PossibleTask> MaximalPossibleTasks(const DofMask& h_OB, const Vector3& E) {
  std::vector<PossibleTask> possible;
  for (unsigned bits = 1; bits < 64; ++bits) {
    DofMask task = DofMask::Zero();
    for (int i = 0; i < 6; ++i) task(i) = (bits >> i) & 1u ? 1.0 : 0.0;
    const SolutionSet set = EnumerateSolutions(h_OB, task, E);
    if (set.no_compensation_needed) {
      possible.push_back({task, "none"});
      continue;
    }
    for (const auto& s : set.solutions) {
      if (s.task_given_up.isZero()) {
        possible.push_back({task, s.Name()});
        break;
      }
    }
  }
  std::vector<PossibleTask> maximal;
  for (const auto& p : possible) {
    bool contained = false;
    for (const auto& q : possible) {
      const bool subset = ((p.task.array() <= q.task.array()).all());
      contained = contained || (subset && q.task != p.task);
    }
    if (!contained) maximal.push_back(p);
  }
  return maximal;
}

std::vector<PossibleTask> RankedReducedTasks(const DofMask& h_OB, const DofMask& task,
                                             const Vector3& E) {
  CheckMask(task, "task");
  std::vector<PossibleTask> ranked;
  for (const PossibleTask& p : MaximalPossibleTasks(h_OB, E)) {
    const DofMask part = task.cwiseProduct(p.task);
    if (part.isZero()) continue;
    bool seen = false;
    for (const PossibleTask& q : ranked) seen = seen || q.task == part;
    if (seen) continue;
    // A part of a possible task is possible; its own solution may free fewer rotations.
    const SolutionSet set = EnumerateSolutions(h_OB, part, E);
    if (set.no_compensation_needed) {
      ranked.push_back({part, "none"});
      continue;
    }
    for (const Solution& s : set.solutions) {
      if (s.task_given_up.isZero()) {
        ranked.push_back({part, s.Name()});
        break;
      }
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const PossibleTask& a, const PossibleTask& b) {
    if (a.task.sum() != b.task.sum()) return a.task.sum() > b.task.sum();
    return a.task.head<3>().sum() > b.task.head<3>().sum();
  });
  return ranked;
}

DofMask SelectSolution(const SolutionSet& set, const std::string& name, const std::string& key,
                       std::string* explanation) {
  auto valid_names = [&] {
    std::vector<std::string> n;
    for (const auto& s : set.solutions) n.push_back("'" + s.Name() + "'");
    return n.empty() ? std::string("none") : JoinAnd(n);
  };
  auto why_none = [&] {
    std::string r;
    for (const auto& s : set.reasons) r += (r.empty() ? "" : "; ") + s;
    return r;
  };
  if (name == "none") {
    if (explanation) *explanation = "no compensation: H = diag(h_OB)";
    return DofMask::Zero();
  }
  if (set.no_compensation_needed) {
    if (name == "auto") {
      if (explanation) *explanation = "fully actuated for this task, no compensation needed";
      return DofMask::Zero();
    }
    throw ConfigError(key,
                      "the vehicle is fully actuated for this task, no compensation is "
                      "needed: use 'none' or 'auto', not '" +
                          name + "'");
  }
  if (set.solutions.empty()) {
    throw ConfigError(key,
                      "no valid solution for this vehicle, task and tracking point: " + why_none());
  }
  if (name == "auto") {
    const Solution& s = set.solutions.front();
    if (explanation) {
      *explanation = "auto picked '" + s.Name() + "' (" + std::to_string(set.solutions.size()) +
                     " valid: " + valid_names() + "; it gives up " +
                     (s.task_given_up.isZero() ? std::string("no task DOF")
                                               : "task DOF " + DofListString(s.task_given_up)) +
                     (s.algorithm1_exact ? "; Algorithm 1 is exact for it)"
                                         : "; Algorithm 1 is not exact for it: use exact_H)");
    }
    return s.freed;
  }
  const DofMask wanted = ParseSolutionName(name, key);
  for (const auto& s : set.solutions) {
    if (s.freed == wanted) {
      if (explanation) *explanation = "solution '" + s.Name() + "'";
      return s.freed;
    }
  }
  throw ConfigError(key, "'" + name +
                             "' is not a valid solution for this vehicle, task and "
                             "tracking point; valid: " +
                             valid_names());
}

}  // namespace handy
