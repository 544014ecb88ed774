// The shipped variant closest to the paper's yaw figures (docs/paper-yaw.md, studies/
// paper-yaw-closest.yaml): the controllers' model without the Munk moment, the plant with it.
// Pins its four peak yaw errors and its distance to the paper (section 2 of the page, computed
// here as it defines it), checks that it is closer than handy's defaults (studies/paper.yaml)
// and that the model differs from the plant in the Munk moment only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "handy/io/builder.h"
#include "handy/io/run.h"
#include "handy/io/study.h"

namespace handy::io {
namespace {

/// Peak yaw error [deg] of the runs H_p, H_r, LOS and SMC of a study, by label.
std::map<std::string, double> PeakYawErrors(const std::string& study_file) {
  const Study study = LoadStudy(std::string(HANDY_SOURCE_DIR) + "/studies/" + study_file);
  const std::vector<Scenario> scenarios = ValidateStudy(study);
  std::map<std::string, double> psi;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const std::string& label = study.runs[i].label;
    if (label != "H_p" && label != "H_r" && label != "LOS" && label != "SMC") continue;  // no-H
    const RunResult r = RunScenario(scenarios[i]);
    EXPECT_EQ(r.status, SimulationStatus::kFinished) << study.runs[i].label << ": " << r.message;
    psi[study.runs[i].label] = r.metrics.max_abs_e_psi_deg;
    std::printf("%s %s: peak yaw error %.4f deg\n", study_file.c_str(), study.runs[i].label.c_str(),
                r.metrics.max_abs_e_psi_deg);
  }
  return psi;
}

/// docs/paper-yaw.md section 2: relative differences to the paper's 25 deg (H_r) and 12.5 deg
/// (H_p), plus 0.5 for each baseline whose yaw error H_r's is not below.
double PaperDistance(std::map<std::string, double> psi) {
  return std::abs(psi["H_r"] - 25.0) / 25.0 + std::abs(psi["H_p"] - 12.5) / 12.5 +
         0.5 * (psi["H_r"] >= psi["LOS"]) + 0.5 * (psi["H_r"] >= psi["SMC"]);
}

TEST(PaperYaw, TheClosestVariantIsPinnedAndCloserThanTheDefaults) {
  std::map<std::string, double> psi = PeakYawErrors("paper-yaw-closest.yaml");
  ASSERT_EQ(psi.size(), 4u);
  // docs/paper-yaw.md section 3 (scripts/paper_yaw.py): 0.4706, 14.9574, 13.5906, 15.0881 deg.
  EXPECT_NEAR(psi["H_p"], 0.4706, 1e-3);
  EXPECT_NEAR(psi["H_r"], 14.9574, 1e-3);
  EXPECT_NEAR(psi["LOS"], 13.5906, 1e-3);
  EXPECT_NEAR(psi["SMC"], 15.0881, 1e-3);
  EXPECT_LT(psi["H_r"], psi["SMC"]);  // what makes it the closest: H_r below SMC ...
  EXPECT_GT(psi["H_r"], psi["LOS"]);  // ... but not below LOS
  const double d = PaperDistance(psi);
  EXPECT_NEAR(d, 1.864, 1e-3);
  // handy's defaults (README "Results": 0.44, 15.02, 13.71, 14.38 deg): d = 2.364.
  const double d_defaults = PaperDistance(PeakYawErrors("paper.yaml"));
  EXPECT_NEAR(d_defaults, 2.364, 1e-3);
  EXPECT_LT(d, d_defaults);
}

TEST(PaperYaw, TheControllersModelLacksTheMunkMomentThePlantHasIt) {
  const BuiltScenario b = BuildScenario(
      LoadScenario(std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-yaw-model-munk.yaml"));
  const BuiltScenario rsm =
      BuildScenario(LoadScenario(std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hr.yaml"));
  ASSERT_TRUE(b.sim.plant);
  EXPECT_FALSE(b.model->params().munk_moment);
  EXPECT_TRUE(b.sim.plant->params().munk_moment);
  // Otherwise both are the RSM of vehicles/rsm.yaml.
  EXPECT_EQ(b.model->M(), rsm.model->M());
  EXPECT_EQ(b.sim.plant->M(), rsm.model->M());
  EXPECT_EQ(b.model->params().quadratic_damping, rsm.model->params().quadratic_damping);
  EXPECT_EQ(b.model->params().buoyancy, rsm.model->params().buoyancy);
}

}  // namespace
}  // namespace handy::io
