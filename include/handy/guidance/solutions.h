// Every valid compensation for a vehicle, a task and a tracking point (paper section 4.3,
// "the method ... can offer several solutions for one problem"; docs/vehicles.md section 2).
//
// A translation required at E but not actuated at O_B is "missing". A solution frees exactly
// one actuated rotation per missing translation (docs/conventions.md section 4) and assigns
// them one to one, under the rules of section 4.3:
//  - rule 2: only translations are compensated, only by actuated rotations; a rotation the
//    task requires must be actuated;
//  - rule 3: not by the rotation about the same axis;
//  - rule 1 in full (docs/conventions.md section 2): rotation a produces translation j at E
//    only through the lever arm e_k along the third axis k, so e_k != 0; jointly, the freed
//    rotations must produce the missing translations independently: [S(E)]_(missing, freed)
//    must be invertible. (Three compensations at once never pass: omega x E is perpendicular
//    to E, a 3 x 3 skew matrix is singular.)
// Every other actuated DOF stays controlled at E; a freed rotation that the task required is
// the task DOF the solution gives up (H_r gives up yaw; H_p gives up only roll control, which
// the task does not ask for).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "handy/actuation/actuation_analysis.h"
#include "handy/common/types.h"

namespace handy {

/// One rotation compensating one translation.
struct CompensationPair {
  int rotation = 3;     ///< 3 roll, 4 pitch, 5 yaw
  int translation = 1;  ///< 0 surge, 1 sway, 2 heave
  int lever_axis = 0;   ///< k: the coordinate of E that is the lever arm
  double lever = 0.0;   ///< [m] e_k
};

struct Solution {
  DofMask freed = DofMask::Zero();  ///< freed actuated rotations (the compensating ones)
  std::vector<CompensationPair> pairs;
  DofMask h_E = DofMask::Zero();           ///< DOFs controlled at E (ControlledAtE)
  Matrix6 H_algorithm1 = Matrix6::Zero();  ///< paper Algorithm 1
  Matrix6 H_exact = Matrix6::Zero();       ///< ExactHandyMatrix
  /// Algorithm 1 gives the same nu_c as the exact H on every input (max abs difference of
  /// H T⁻¹ diag(h_E) below 1e-12 relative). The notes' "one compensation with e_y = 0" covers
  /// RSM's roll and yaw; in general Algorithm 1 is exact iff no freed rotation moves E along a
  /// controlled translation other than its own (one pitch compensation of heave with e_z != 0
  /// is NOT exact: e_z q_c stays in the surge of E).
  bool algorithm1_exact = false;
  /// The cross terms Algorithm 1 leaves, e.g. "0.1 q_c in the surge of E" (empty when exact).
  std::vector<std::string> cross_terms;
  DofMask task_given_up = DofMask::Zero();     ///< task DOFs not controlled at E
  DofMask control_given_up = DofMask::Zero();  ///< actuated DOFs no longer controlled (= freed)
  std::vector<std::string> warnings;           ///< short lever arms (LeverArmWarning)

  /// "roll" or "yaw+pitch": the name the scenario's controller.solution accepts.
  std::string Name() const;
  /// Multi-line description: pairs with lever arms, h_E, what is given up, exactness, H.
  std::string Describe() const;
};

struct SolutionSet {
  DofMask h_OB = DofMask::Zero();
  DofMask task = DofMask::Zero();
  Vector3 E = Vector3::Zero();
  DofMask missing = DofMask::Zero();    ///< task translations not actuated
  bool no_compensation_needed = false;  ///< nothing missing: "fully actuated for this task"
  std::vector<Solution> solutions;      ///< in the order: fewer task DOFs given up first
  /// Why there is no solution (empty when there is one): which DOF, which rule.
  std::vector<std::string> reasons;
  /// Notes on DOFs actuated only in combination (from the actuation analysis).
  std::vector<std::string> notes;

  std::string Report() const;
};

/// Enumerates every valid solution for (h_OB, task, E). task: DOFs required at E (0/1).
/// Throws ConfigError for a mask that is not 0/1 or a non-finite E.
SolutionSet EnumerateSolutions(const DofMask& h_OB, const DofMask& task, const Vector3& E,
                               double min_lever = 0.05);

/// The same from an actuation analysis; adds a note when a missing DOF is actuated only in a
/// fixed combination ("the method does not apply to the coupled pair").
SolutionSet EnumerateSolutions(const ActuationAnalysis& analysis, const DofMask& task,
                               const Vector3& E, double min_lever = 0.05);

/// A task that can be done and how: the largest sets of DOFs that some solution controls at E
/// (none given up), each with the solution's name ("none" when nothing is compensated).
struct PossibleTask {
  DofMask task;
  std::string solution;
};
/// The maximal possible tasks for h_OB and E (no possible task contains another).
std::vector<PossibleTask> MaximalPossibleTasks(const DofMask& h_OB, const Vector3& E);

/// The parts of `task` that h_OB can still do at E, best first, each with the solution that does
/// it (the first of EnumerateSolutions giving up nothing; "none" when nothing is missing): the
/// intersections of `task` with the maximal possible tasks (MaximalPossibleTasks), each once,
/// empty ones left out, ranked by the task DOFs kept (more first), then the translations kept
/// (the task is where E goes, and the method gives up rotations to keep translations, paper
/// section 4), then MaximalPossibleTasks' order. `handy solutions` lists them in this order when
/// the task has no solution; the reconfiguring controller picks the first.
std::vector<PossibleTask> RankedReducedTasks(const DofMask& h_OB, const DofMask& task,
                                             const Vector3& E);

/// Resolves a scenario's controller.solution: "none", "auto", or a '+'-joined set of rotations
/// ("roll", "yaw+pitch"). Returns the freed-rotation mask and writes a sentence saying which
/// solution was picked (and why, for "auto": fewest task DOFs given up, then Algorithm 1
/// exact, then the enumeration order). Throws ConfigError(key, ...) when the named solution is
/// not valid, listing the valid ones.
DofMask SelectSolution(const SolutionSet& set, const std::string& name, const std::string& key,
                       std::string* explanation);

}  // namespace handy
