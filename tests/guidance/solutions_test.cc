// Solution enumeration: the expected lists per shipped vehicle, written by hand
// first, then property tests over random layouts, tracking points and tasks.
#include "handy/guidance/solutions.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "handy/actuation/thrusters.h"
#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/kinematics/kinematics.h"
#include "testing/fixtures.h"
#include "testing/shipped_vehicles.h"

namespace handy {
namespace {

using testing::kHeave;
using testing::kPitch;
using testing::kRoll;
using testing::kSurge;
using testing::kSway;
using testing::kYaw;
using testing::LoadShipped;
using testing::Mask;

const DofMask kPaperTask = Mask({kSurge, kSway, kHeave, kYaw});
const Vector3 kPaperE(0.2, 0.0, 0.2);

DofMask ActuatedOf(const std::string& file) {
  return ActuatedDofs(ConfigurationMatrix(LoadShipped(file).thrusters));
}

// The property H must have (docs/conventions.md section 2): with
// nu_c = H T⁻¹ diag(h_E) nu~_E, nu_c vanishes on every non-actuated DOF and T nu_c equals
// nu~_E on every DOF controlled at E. Returns the largest violation over `samples` inputs.
double PropertyViolation(const Matrix6& H, const DofMask& h_OB, const DofMask& h_E,
                         const Vector3& E, testing::Rng* rng, int samples = 4) {
  const Matrix6 T = TrackingTransform(E), Ti = TrackingTransformInverse(E);
  double worst = 0.0;
  for (int s = 0; s < samples; ++s) {
    const Vector6 nu_tilde = rng->Vec6(-1.0, 1.0);
    const Vector6 nu_c = H * Ti * h_E.asDiagonal() * nu_tilde;
    const Vector6 nu_E = T * nu_c;
    for (int i = 0; i < 6; ++i) {
      if (h_OB(i) == 0.0) worst = std::max(worst, std::abs(nu_c(i)));
      if (h_E(i) != 0.0) worst = std::max(worst, std::abs(nu_E(i) - nu_tilde(i)));
    }
  }
  return worst;
}

const Solution* Find(const SolutionSet& set, const std::string& name) {
  for (const auto& s : set.solutions) {
    if (s.Name() == name) return &s;
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------
// RSM, the paper's task, E = [0.2, 0, 0.2]. By hand: sway is the one missing translation;
// the actuated rotations are roll and yaw. Roll (x-axis) makes sway (y) through e_z = 0.2 and
// yaw (z-axis) through e_x = 0.2; both pass rules 1 and 3. So exactly two solutions:
//   'roll' = H_p: h_E = [1,1,1,0,0,1], gives up no task DOF (only roll control), H(4,2) = -1/e_z;
//   'yaw'  = H_r: h_E = [1,1,1,1,0,0], gives up the task's yaw, H(6,2) = +1/e_x   (eq. 22).
// One compensation with e_y = 0: Algorithm 1 is exact for both.
TEST(Solutions, RsmPaperTaskIsExactlyHpAndHr) {
  const SolutionSet set = EnumerateSolutions(ActuatedOf("rsm.yaml"), kPaperTask, kPaperE);
  ASSERT_EQ(set.solutions.size(), 2u) << set.Report();
  EXPECT_EQ(set.missing, Mask({kSway}));
  const Solution& p = set.solutions[0];
  const Solution& r = set.solutions[1];
  EXPECT_EQ(p.Name(), "roll");
  EXPECT_EQ(r.Name(), "yaw");
  EXPECT_EQ(p.h_E, testing::HeP());
  EXPECT_EQ(r.h_E, testing::HeR());
  EXPECT_TRUE(p.task_given_up.isZero());
  EXPECT_EQ(p.control_given_up, Mask({kRoll}));
  EXPECT_EQ(r.task_given_up, Mask({kYaw}));
  Matrix6 Hp = Matrix6(testing::RsmActuated().asDiagonal()), Hr = Hp;
  Hp(3, 1) = -1.0 / 0.2;  // eq. (22)
  Hr(5, 1) = 1.0 / 0.2;
  EXPECT_LT((p.H_algorithm1 - Hp).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.H_algorithm1 - Hr).cwiseAbs().maxCoeff(), 1e-12);
  // The exact H equals Algorithm 1's for RSM.
  EXPECT_LT((p.H_exact - Hp).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.H_exact - Hr).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(p.algorithm1_exact);
  EXPECT_TRUE(r.algorithm1_exact);
  EXPECT_TRUE(p.warnings.empty());
}

// By hand: with E on the x-axis (e_z = 0) roll has no lever for sway (rule 1), only yaw is
// left; with E on the z-axis (e_x = 0) yaw has none, only roll.
TEST(Solutions, RsmTrackingPointOnAnAxisLeavesOne) {
  const DofMask h = testing::RsmActuated();
  const SolutionSet x_axis = EnumerateSolutions(h, kPaperTask, Vector3(0.2, 0, 0));
  ASSERT_EQ(x_axis.solutions.size(), 1u);
  EXPECT_EQ(x_axis.solutions[0].Name(), "yaw");
  const SolutionSet z_axis = EnumerateSolutions(h, kPaperTask, Vector3(0, 0, 0.2));
  ASSERT_EQ(z_axis.solutions.size(), 1u);
  EXPECT_EQ(z_axis.solutions[0].Name(), "roll");
  // On both axes at once (E = O_B) nothing is left, and the reason names rule 1.
  const SolutionSet origin = EnumerateSolutions(h, kPaperTask, Vector3::Zero());
  EXPECT_TRUE(origin.solutions.empty());
  ASSERT_FALSE(origin.reasons.empty());
  EXPECT_NE(origin.reasons[0].find("rule 1"), std::string::npos);
  // E at the bow but high on x and 0 on z, and the task needs no yaw: still only yaw.
  const SolutionSet near = EnumerateSolutions(h, kPaperTask, Vector3(0.2, 0, 0.02));
  ASSERT_EQ(near.solutions.size(), 2u);
  const Solution* roll = Find(near, "roll");
  ASSERT_NE(roll, nullptr);
  ASSERT_EQ(roll->warnings.size(), 1u);  // lever e_z = 0.02 m < 0.05 m
  EXPECT_NE(roll->warnings[0].find("e_z = 0.02 m"), std::string::npos) << roll->warnings[0];
}

// By hand: e_y != 0 keeps both solutions (levers e_z, e_x unchanged) but Algorithm 1 is no
// longer exact: roll's column of S(E), (0, -e_z, e_y), also moves E in heave, and yaw's,
// (-e_y, e_x, 0), in surge. The exact H removes those cross terms.
TEST(Solutions, RsmWithLateralOffsetNeedsExactH) {
  const Vector3 E(0.2, 0.1, 0.2);
  const SolutionSet set = EnumerateSolutions(testing::RsmActuated(), kPaperTask, E);
  ASSERT_EQ(set.solutions.size(), 2u);
  testing::Rng rng(3);
  for (const auto& s : set.solutions) {
    EXPECT_FALSE(s.algorithm1_exact) << s.Name();
    EXPECT_LT(PropertyViolation(s.H_exact, set.h_OB, s.h_E, E, &rng), 1e-12);
    // Algorithm 1 fails the property by a visible amount.
    EXPECT_GT(PropertyViolation(s.H_algorithm1, set.h_OB, s.h_E, E, &rng), 1e-3) << s.Name();
  }
  // The cross term for roll, concretely: a pure sway request nu~_E = e_2 leaves heave at E
  // equal to e_y p_c = 0.1 * (-1/e_z) = -0.5 with Algorithm 1.
  const Solution* roll = Find(set, "roll");
  ASSERT_NE(roll, nullptr);
  const Vector6 nu_c = roll->H_algorithm1 * TrackingTransformInverse(E) * roll->h_E.asDiagonal() *
                       Vector6::Unit(kSway);
  EXPECT_NEAR((TrackingTransform(E) * nu_c)(kHeave), -0.5, 1e-12);
}

// RSM with T4 failed, the paper's task. By hand: surge and yaw are the only independent DOFs
// (heave and roll only together, K = -0.2 Z), so sway and heave are both missing and the only
// actuated rotation is yaw: no solution (two missing translations need two rotations).
// Tasks still possible with E = [0.2, 0, 0.2]: {surge, yaw} directly, {surge, sway} with yaw
// compensating sway (giving up yaw). Heave is possible in no task: yaw cannot make heave
// (rule 3) and no other rotation is actuated.
TEST(Solutions, FailedVerticalHasNoSolutionAndSaysWhy) {
  const ConfigMatrix B = ConfigurationMatrix(LoadShipped("rsm-failed-vertical.yaml").thrusters);
  const ActuationAnalysis a = AnalyzeActuation(B);
  const SolutionSet set = EnumerateSolutions(a, kPaperTask, kPaperE);
  EXPECT_TRUE(set.solutions.empty());
  EXPECT_EQ(set.missing, Mask({kSway, kHeave}));
  // The first obstacle found is heave: yaw is about the heave axis (rule 3), and roll, which
  // could make heave through e_y, is not actuated on its own (rule 2).
  ASSERT_EQ(set.reasons.size(), 1u) << set.Report();
  EXPECT_NE(set.reasons[0].find("heave cannot be compensated"), std::string::npos);
  EXPECT_NE(set.reasons[0].find("yaw: rule 3"), std::string::npos) << set.reasons[0];
  EXPECT_NE(set.reasons[0].find("roll: not actuated (rule 2)"), std::string::npos);
  // Sway alone could be compensated by yaw, but then two missing need two rotations.
  const SolutionSet two =
      EnumerateSolutions(a.independent, Mask({kSway, kHeave}), Vector3(0.2, 0.1, 0.2));
  ASSERT_EQ(two.reasons.size(), 1u);
  EXPECT_NE(two.reasons[0].find("heave cannot be compensated"), std::string::npos);
  ASSERT_EQ(set.notes.size(), 1u);
  EXPECT_NE(set.notes[0].find("heave and roll only together: K = -0.2 Z"), std::string::npos);
  EXPECT_NE(set.notes[0].find("does not apply"), std::string::npos);

  const std::vector<PossibleTask> tasks = MaximalPossibleTasks(a.independent, kPaperE);
  ASSERT_EQ(tasks.size(), 2u);
  bool sway_by_yaw = false, surge_yaw = false;
  for (const auto& t : tasks) {
    sway_by_yaw = sway_by_yaw || (t.task == Mask({kSurge, kSway}) && t.solution == "yaw");
    surge_yaw = surge_yaw || (t.task == Mask({kSurge, kYaw}) && t.solution == "none");
  }
  EXPECT_TRUE(sway_by_yaw);
  EXPECT_TRUE(surge_yaw);
  // A heave-only task: yaw is the only candidate and rule 3 rejects it.
  const SolutionSet heave = EnumerateSolutions(a, Mask({kHeave}), kPaperE);
  ASSERT_EQ(heave.reasons.size(), 1u);
  EXPECT_NE(heave.reasons[0].find("yaw: rule 3"), std::string::npos) << heave.reasons[0];
}

// What reconfiguration after T4's failure picks: the parts of the paper task still possible,
// best first. Both keep two task DOFs; surge and sway (by yaw) keep two translations, surge and
// yaw one, so the position of E comes first.
TEST(Solutions, RankedReducedTasksOfRsmWithoutT4) {
  const DofMask h_OB = Mask({kSurge, kYaw});  // T1, T2 left; T3 makes heave and roll together
  const std::vector<PossibleTask> ranked = RankedReducedTasks(h_OB, kPaperTask, kPaperE);
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(ranked[0].task, Mask({kSurge, kSway}));
  EXPECT_EQ(ranked[0].solution, "yaw");
  EXPECT_EQ(ranked[1].task, Mask({kSurge, kYaw}));
  EXPECT_EQ(ranked[1].solution, "none");
  // A task that is a part of a possible one: its own solution (no compensation for surge).
  const std::vector<PossibleTask> surge = RankedReducedTasks(h_OB, Mask({kSurge}), kPaperE);
  ASSERT_EQ(surge.size(), 1u);  // both maximal tasks give surge: listed once
  EXPECT_EQ(surge[0].task, Mask({kSurge}));
  EXPECT_EQ(surge[0].solution, "none");
  // More task DOFs kept first: surge, sway, yaw by roll before anything with two.
  const std::vector<PossibleTask> rsm =
      RankedReducedTasks(testing::RsmActuated(), Mask({kSurge, kSway, kPitch, kYaw}), kPaperE);
  ASSERT_FALSE(rsm.empty());
  EXPECT_EQ(rsm[0].task, Mask({kSurge, kSway, kYaw}));
  EXPECT_EQ(rsm[0].solution, "roll");
  for (size_t i = 1; i < rsm.size(); ++i) EXPECT_LE(rsm[i].task.sum(), rsm[i - 1].task.sum());
}

// BlueROV2: surge, sway, heave, roll and yaw independent, so the paper's task misses nothing.
TEST(Solutions, BlueRov2NeedsNoCompensation) {
  const SolutionSet set = EnumerateSolutions(ActuatedOf("bluerov2.yaml"), kPaperTask, kPaperE);
  EXPECT_TRUE(set.no_compensation_needed);
  EXPECT_TRUE(set.solutions.empty());
  EXPECT_NE(set.Report().find("fully actuated for this task, no compensation needed"),
            std::string::npos);
  std::string why;
  EXPECT_TRUE(SelectSolution(set, "auto", "controller.solution", &why).isZero());
  EXPECT_EQ(why, "fully actuated for this task, no compensation needed");
  EXPECT_THROW(SelectSolution(set, "roll", "controller.solution", nullptr), ConfigError);
  // A task with pitch is impossible (rule 2) for every E.
  const SolutionSet pitch = EnumerateSolutions(set.h_OB, Mask({kSurge, kPitch}), kPaperE);
  ASSERT_EQ(pitch.reasons.size(), 1u);
  EXPECT_NE(pitch.reasons[0].find("rule 2: pitch"), std::string::npos);
}

// Torpedo with a stern thruster cross, E = [0.8, 0, 0.1] (bow, just under the hull).
// By hand, actuated: surge, pitch, yaw.
//  - Paper task (surge, sway, heave, yaw): sway and heave missing; pitch cannot make heave's
//    partner sway (rule 3: sway is along pitch's axis), yaw cannot make heave (rule 3), so the
//    only assignment is sway by yaw (lever e_x = 0.8) and heave by pitch (lever e_x = 0.8):
//    one solution 'yaw+pitch', giving up the task's yaw; two compensations, so Algorithm 1 is
//    not exact (pitch also moves E in surge by e_z q).
//  - Task (surge, sway, heave): the same pair, giving up no task DOF.
//  - Task (surge, heave, yaw): heave by pitch only ('pitch'); one compensation with e_y = 0,
//    yet Algorithm 1 is not exact because e_z = 0.1 puts e_z q_c into the surge of E.
//  - Task (surge, sway, yaw): sway by yaw only ('yaw', giving up yaw); exact (yaw moves E
//    only along y when e_y = 0).
TEST(Solutions, TorpedoTwoCompensationsAtOnce) {
  const DofMask h = ActuatedOf("torpedo-x4.yaml");
  const Vector3 E(0.8, 0.0, 0.1);
  const SolutionSet paper = EnumerateSolutions(h, kPaperTask, E);
  ASSERT_EQ(paper.solutions.size(), 1u) << paper.Report();
  const Solution& s = paper.solutions[0];
  EXPECT_EQ(s.Name(), "yaw+pitch");
  ASSERT_EQ(s.pairs.size(), 2u);
  EXPECT_EQ(s.pairs[0].translation, kSway);
  EXPECT_EQ(s.pairs[0].rotation, kYaw);
  EXPECT_EQ(s.pairs[1].translation, kHeave);
  EXPECT_EQ(s.pairs[1].rotation, kPitch);
  EXPECT_EQ(s.task_given_up, Mask({kYaw}));
  EXPECT_EQ(s.h_E, Mask({kSurge, kSway, kHeave}));
  EXPECT_FALSE(s.algorithm1_exact);
  testing::Rng rng(11);
  EXPECT_LT(PropertyViolation(s.H_exact, h, s.h_E, E, &rng), 1e-12);
  EXPECT_GT(PropertyViolation(s.H_algorithm1, h, s.h_E, E, &rng), 1e-3);

  const SolutionSet no_yaw = EnumerateSolutions(h, Mask({kSurge, kSway, kHeave}), E);
  ASSERT_EQ(no_yaw.solutions.size(), 1u);
  EXPECT_EQ(no_yaw.solutions[0].Name(), "yaw+pitch");
  EXPECT_TRUE(no_yaw.solutions[0].task_given_up.isZero());

  const SolutionSet heave = EnumerateSolutions(h, Mask({kSurge, kHeave, kYaw}), E);
  ASSERT_EQ(heave.solutions.size(), 1u);
  EXPECT_EQ(heave.solutions[0].Name(), "pitch");
  EXPECT_FALSE(heave.solutions[0].algorithm1_exact);
  const SolutionSet heave_axis =
      EnumerateSolutions(h, Mask({kSurge, kHeave, kYaw}), Vector3(0.8, 0, 0));
  ASSERT_EQ(heave_axis.solutions.size(), 1u);
  EXPECT_TRUE(heave_axis.solutions[0].algorithm1_exact);

  const SolutionSet sway = EnumerateSolutions(h, Mask({kSurge, kSway, kYaw}), E);
  ASSERT_EQ(sway.solutions.size(), 1u);
  EXPECT_EQ(sway.solutions[0].Name(), "yaw");
  EXPECT_TRUE(sway.solutions[0].algorithm1_exact);
  EXPECT_EQ(sway.solutions[0].task_given_up, Mask({kYaw}));
}

// Three compensations at once never work: omega x E is perpendicular to E.
TEST(Solutions, ThreeCompensationsAreJointlySingular) {
  const DofMask rotations_only = Mask({kRoll, kPitch, kYaw});
  const SolutionSet set =
      EnumerateSolutions(rotations_only, Mask({kSurge, kSway, kHeave}), Vector3(0.3, 0.2, 0.1));
  EXPECT_TRUE(set.solutions.empty());
  ASSERT_FALSE(set.reasons.empty());
  EXPECT_NE(set.reasons[0].find("perpendicular to E"), std::string::npos) << set.reasons[0];
}

// Bad input names the argument in the guidance module's own words (task, tracking_point); the
// caller adds its section (the scenario builder: controller.).
TEST(Solutions, BadInputNamesItsOwnKey) {
  const auto key_of = [](const DofMask& task, const Vector3& E) {
    try {
      EnumerateSolutions(testing::RsmActuated(), task, E);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of(kPaperTask, Vector3(0.2, std::nan(""), 0.2)), "tracking_point");
  DofMask half = kPaperTask;
  half(0) = 0.5;
  EXPECT_EQ(key_of(half, kPaperE), "task");
}

TEST(Solutions, SelectByNameAndAuto) {
  const SolutionSet set = EnumerateSolutions(testing::RsmActuated(), kPaperTask, kPaperE);
  std::string why;
  EXPECT_EQ(SelectSolution(set, "yaw", "controller.solution", &why), Mask({kYaw}));
  EXPECT_EQ(SelectSolution(set, "auto", "controller.solution", &why), Mask({kRoll}));
  EXPECT_NE(why.find("auto picked 'roll'"), std::string::npos) << why;
  try {
    SelectSolution(set, "pitch", "controller.solution", nullptr);
    FAIL() << "pitch is not a solution";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "controller.solution");
    EXPECT_NE(e.message().find("valid: 'roll' and 'yaw'"), std::string::npos) << e.what();
  }
  const SolutionSet torpedo =
      EnumerateSolutions(ActuatedOf("torpedo-x4.yaml"), kPaperTask, Vector3(0.8, 0, 0.1));
  EXPECT_EQ(SelectSolution(torpedo, "pitch+yaw", "k", nullptr), Mask({kPitch, kYaw}));
  EXPECT_THROW(
      SelectSolution(EnumerateSolutions(testing::RsmActuated(), Mask({kSurge, kPitch}), kPaperE),
                     "auto", "controller.solution", nullptr),
      ConfigError);
}

// ---------------------------------------------------------------------------------------
// Property tests: seeded random thruster layouts, tracking points and tasks.

struct Counts {
  int layouts = 0, solution_sets = 0, solutions = 0, two_at_once = 0, alg1_exact = 0,
      alg1_inexact = 0, fully_actuated = 0, none = 0, subsets_checked = 0;
};

std::vector<Thruster> RandomLayout(testing::Rng* rng) {
  const int n = 1 + static_cast<int>(rng->Uniform(0.0, 7.999));
  std::vector<Thruster> t;
  for (int k = 0; k < n; ++k) {
    Vector3 d = Vector3::Zero();
    if (rng->Uniform(0, 1) < 0.85) {
      d(static_cast<int>(rng->Uniform(0, 2.999))) = rng->Uniform(0, 1) < 0.5 ? -1.0 : 1.0;
    } else {
      d = rng->Vec3(-1, 1);
    }
    Vector3 r;
    for (int i = 0; i < 3; ++i) r(i) = rng->Uniform(0, 1) < 0.4 ? 0.0 : rng->Uniform(-0.6, 0.6);
    t.push_back({"t" + std::to_string(k), r, d});
  }
  return t;
}

Vector3 RandomPoint(testing::Rng* rng) {
  Vector3 E;
  for (int i = 0; i < 3; ++i) E(i) = rng->Uniform(0, 1) < 0.3 ? 0.0 : rng->Uniform(-0.5, 0.5);
  return E;
}

DofMask RandomTask(testing::Rng* rng) {
  DofMask t = DofMask::Zero();
  while (t.isZero()) {
    for (int i = 0; i < 6; ++i) t(i) = rng->Uniform(0, 1) < (i < 3 ? 0.7 : 0.35) ? 1.0 : 0.0;
  }
  return t;
}

// Algorithm 1 is exact iff no freed rotation moves E along a controlled translation other
// than the one it compensates (column a of S(E) zero off its own row on h_E). Then the
// Sigma entries Algorithm 1 writes for the other missing translations vanish too (Sigma(a, j)
// != 0 exactly when S(j, a) != 0: the same lever e_k). This covers the notes' case (one
// compensation of sway by roll or yaw with e_y = 0) and also, e.g., E on the z-axis with
// surge by pitch and sway by roll at once.
bool Algorithm1ExactByStructure(const Solution& s, const Vector3& E) {
  const Matrix3 S = PaperS(E);
  for (const auto& p : s.pairs) {
    const int a = p.rotation - 3;
    for (int i = 0; i < 3; ++i) {
      if (i != p.translation && s.h_E(i) != 0.0 && S(i, a) != 0.0) return false;
    }
  }
  return true;
}

TEST(SolutionProperties, RandomLayoutsPointsAndTasks) {
  testing::Rng rng(2024);
  Counts c;
  for (int trial = 0; trial < 10000; ++trial) {
    const std::vector<Thruster> layout = RandomLayout(&rng);
    const DofMask h_OB = ActuatedDofs(ConfigurationMatrix(layout));
    if (h_OB.isZero()) continue;
    ++c.layouts;
    for (int rep = 0; rep < 6; ++rep) {
      const Vector3 E = RandomPoint(&rng);
      const DofMask task = RandomTask(&rng);
      const SolutionSet set = EnumerateSolutions(h_OB, task, E);
      ++c.solution_sets;
      if (set.no_compensation_needed) {
        ++c.fully_actuated;
        const DofMask h_E = ControlledAtE(task, h_OB, DofMask::Zero());
        EXPECT_LT(PropertyViolation(Matrix6(h_OB.asDiagonal()), h_OB, h_E, E, &rng), 1e-12);
        continue;
      }
      if (set.solutions.empty()) ++c.none;
      for (const Solution& s : set.solutions) {
        ++c.solutions;
        if (s.pairs.size() > 1) ++c.two_at_once;
        // The exact H everywhere.
        EXPECT_LT(PropertyViolation(s.H_exact, h_OB, s.h_E, E, &rng), 1e-9)
            << "E = " << E.transpose() << "\n"
            << s.Describe();
        // Algorithm 1 exactly where it is exact, and failing elsewhere.
        const double alg1 = PropertyViolation(s.H_algorithm1, h_OB, s.h_E, E, &rng);
        EXPECT_EQ(s.algorithm1_exact, Algorithm1ExactByStructure(s, E)) << s.Describe();
        if (s.algorithm1_exact) {
          ++c.alg1_exact;
          EXPECT_LT(alg1, 1e-9) << s.Describe();
        } else {
          ++c.alg1_inexact;
          EXPECT_GT(alg1, 1e-9) << s.Describe();
        }
        // One freed rotation per missing translation, one to one, rules 1-3 hold.
        EXPECT_EQ(s.freed.sum(), set.missing.sum());
        EXPECT_NO_THROW(CheckDesignRules(h_OB, s.h_E, E)) << s.Describe();
      }
      // Completeness: a set F of actuated rotations with |F| = |missing| is returned exactly
      // when the task rows of T restricted to the actuated DOFs are invertible.
      if (!set.reasons.empty() && set.reasons[0].rfind("rule 2", 0) == 0) continue;
      std::vector<int> rot;
      for (int i = 3; i < 6; ++i) {
        if (h_OB(i) != 0.0) rot.push_back(i);
      }
      const int m = static_cast<int>(set.missing.sum());
      for (unsigned bits = 0; bits < (1u << rot.size()); ++bits) {
        if (__builtin_popcount(bits) != m) continue;
        DofMask freed = DofMask::Zero();
        for (size_t i = 0; i < rot.size(); ++i) {
          if (bits & (1u << i)) freed(rot[i]) = 1.0;
        }
        const DofMask h_E = ControlledAtE(task, h_OB, freed);
        std::vector<int> rows, cols;
        for (int i = 0; i < 6; ++i) {
          if (h_E(i) != 0.0) rows.push_back(i);
          if (h_OB(i) != 0.0) cols.push_back(i);
        }
        ASSERT_EQ(rows.size(), cols.size());
        Eigen::MatrixXd A(rows.size(), cols.size());
        const Matrix6 T = TrackingTransform(E);
        for (size_t r = 0; r < rows.size(); ++r)
          for (size_t k = 0; k < cols.size(); ++k) A(r, k) = T(rows[r], cols[k]);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
        const bool solvable = lu.rank() == A.rows();
        bool returned = false;
        for (const auto& s : set.solutions) returned = returned || s.freed == freed;
        EXPECT_EQ(returned, solvable)
            << "freed " << freed.transpose() << " E " << E.transpose() << "\n"
            << set.Report();
        ++c.subsets_checked;
      }
    }
  }
  std::printf(
      "layouts %d, sets %d, solutions %d (two at once %d; Algorithm 1 exact %d, not "
      "exact %d), fully actuated %d, no solution %d, freed sets checked %d\n",
      c.layouts, c.solution_sets, c.solutions, c.two_at_once, c.alg1_exact, c.alg1_inexact,
      c.fully_actuated, c.none, c.subsets_checked);
  // The sample must exercise every case, or the test proves little.
  EXPECT_GT(c.solutions, 1000);
  EXPECT_GT(c.two_at_once, 100);
  EXPECT_GT(c.alg1_exact, 100);
  EXPECT_GT(c.alg1_inexact, 100);
  EXPECT_GT(c.fully_actuated, 100);
  EXPECT_GT(c.none, 100);
}

// The notes' statement, checked on its own: for one compensation of sway with e_y = 0 by roll
// or yaw (RSM-like layouts), Algorithm 1 equals the exact H.
TEST(SolutionProperties, OneSwayCompensationWithZeroEyIsAlgorithm1) {
  testing::Rng rng(5);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Vector3 E{rng.Uniform(-0.5, 0.5), 0.0, rng.Uniform(-0.5, 0.5)};
    const SolutionSet set = EnumerateSolutions(testing::RsmActuated(), kPaperTask, E);
    for (const auto& s : set.solutions) {
      EXPECT_LT((s.H_algorithm1 - s.H_exact).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_TRUE(s.algorithm1_exact);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1000);
}

}  // namespace
}  // namespace handy
