// The Handy matrix H (paper section 4): Algorithm 1, the design rules 1-3 of section 4.3,
// and the exact H obtained by solving the task rows of T on the actuated DOFs.
//
// DOF masks (paper eq. 23) are 6-vectors of 0/1 in the order surge, sway, heave, roll, pitch,
// yaw: h_OB marks the DOFs actuated at the body origin, h_E the DOFs controlled at E.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "handy/common/error.h"
#include "handy/common/types.h"

namespace handy {

/// The design rules of section 4.3, and the count condition of a solution.
enum class DesignRule {
  kRule1,  ///< E differs from O_B, and a compensating rotation has a lever arm to E
  kRule2,  ///< only translations are compensated, only by actuated rotations
  kRule3,  ///< not by the rotation about the same axis
  kOneRotationPerTranslation,  ///< one freed actuated rotation per missing translation
};

/// A compensation that breaks a design rule; rule() says which (nobody parses the message).
/// The key is "tracking_point" (rule 1 about E at O_B or a singular T), "h_E" or
/// "freed_rotations".
class DesignRuleError : public ConfigError {
 public:
  DesignRuleError(DesignRule rule, std::string key, const std::string& message)
      : ConfigError(std::move(key), message), rule_(rule) {}
  DesignRule rule() const noexcept { return rule_; }

 private:
  DesignRule rule_;
};

/// Why `rotation` (3..5) cannot produce `translation` (0..2) at E: rule 3 (the same axis) or
/// rule 1 in its lever-arm form (the lever e_k along the third axis is zero). The one place
/// these two rules are coded; CheckDesignRules and EnumerateSolutions both ask it.
struct CompensationObstacle {
  DesignRule rule;
  std::string message;  ///< "rule 3 (section 4.3): roll cannot compensate surge, ..."
};
std::optional<CompensationObstacle> FindCompensationObstacle(int rotation, int translation,
                                                             const Vector3& E);

/// Algorithm 1 exactly as printed, 0-based: H = diag(h_OB); Sigma = skew(eps) with
/// eps_k = 1/e_k for e_k != 0, else 0 (the matrix eq. 24 shows, docs/conventions.md section 1);
/// for every actuated rotation i not controlled at E and every translation j controlled at E
/// but not actuated, j != i-3: H(i, j) = Sigma(i-3, j). No rule is checked here.
Matrix6 HandyMatrixAlgorithm1(const DofMask& h_OB, const DofMask& h_E, const Vector3& E) noexcept;

/// Checks the design rules of section 4.3 for a compensation (h_OB, h_E, E); throws
/// DesignRuleError (its rule() and its message name the rule broken):
///  - rule 1: E differs from O_B, and (full form, docs/conventions.md section 2) a rotation about
///    axis a produces translation j at E only through the lever arm e_k along the third axis k,
///    so e_k != 0 is required;
///  - rule 2: only linear velocities are compensated, and only by angular velocities: a rotation
///    required at E must be actuated, and an actuated translation must stay controlled;
///  - rule 3: a translation cannot be compensated by the rotation about the same axis.
/// Also: one freed actuated rotation per missing translation, each with a valid partner.
void CheckDesignRules(const DofMask& h_OB, const DofMask& h_E, const Vector3& E);

/// CheckDesignRules, then Algorithm 1.
Matrix6 HandyMatrix(const DofMask& h_OB, const DofMask& h_E, const Vector3& E);

/// H from the exact solution of [T]_(controlled at E, actuated) nu_c,act = nu~_E,controlled
/// (docs/conventions.md section 2), written in Algorithm 1's form so that
/// H T⁻¹ diag(h_E) gives that solution; rotational columns that diag(h_E) zeroes are set to
/// h_OB(k) e_k, which makes it equal Algorithm 1's H for one compensation with e_y = 0.
/// Throws ConfigError when the restricted system is not square or singular.
Matrix6 ExactHandyMatrix(const DofMask& h_OB, const DofMask& h_E, const Vector3& E);

/// h_E for a task: every DOF of the task or actuated at O_B, except the freed rotations
/// ("a solution frees exactly one actuated rotation per missing translation; every other
/// actuated DOF stays controlled", docs/conventions.md section 4).
DofMask ControlledAtE(const DofMask& task, const DofMask& h_OB, const DofMask& freed_rotations);

/// Parses "surge,sway,heave,yaw" (or "roll", "yaw+pitch", ...) into a mask; throws ConfigError.
DofMask ParseDofList(const std::string& list, const std::string& key);
/// "surge, sway, heave, yaw" for a mask.
std::string DofListString(const DofMask& mask);

/// The name of a solution, from the rotations it frees: "none", "roll", "yaw", "pitch", or a
/// '+'-joined set listed from yaw to roll ("yaw+pitch"). The one place names are made.
std::string SolutionName(const DofMask& freed_rotations);
/// The freed rotations a solution name stands for: "none", or rotations joined with '+' (or
/// ',') in any order. Throws ConfigError(key, ...) for an unknown DOF or a translation.
DofMask ParseSolutionName(const std::string& name, const std::string& key);

}  // namespace handy
