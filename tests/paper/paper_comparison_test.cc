// The paper's section 5 claims on the shipped study (studies/paper.yaml, run as handy compare
// runs it): every controller but no-H keeps E within about twice its measured peak error in x,
// y and z (a few mm); no-H shows the lateral error it cannot correct; H_p and H_r have peak
// position errors within a factor 2; H_r's peak yaw error is at least 5 times H_p's; H_r, LOS
// and SMC deflect in yaw within a factor 3 of each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

#include "handy/io/study.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

TEST(PaperComparison, TheClaimsOfSection5Hold) {
  handy::testing::TempDir dir;
  const Study study = LoadStudy(std::string(HANDY_SOURCE_DIR) + "/studies/paper.yaml");
  const StudyResult r = RunStudy(study, ValidateStudy(study), dir.path() / "paper", {});
  EXPECT_TRUE(r.ok());
  std::map<std::string, Metrics> m;
  for (const StudyRunOutcome& o : r.runs) {
    m[o.label] = o.result.metrics;
    std::printf(
        "%-5s %-18s peak |e| x %.2f y %.2f z %.2f mm, yaw error %.2f deg, roll %.2f deg, "
        "thrust %.2f N\n",
        o.label.c_str(), o.StatusText().c_str(), 1e3 * o.result.metrics.max_abs_e_x_m,
        1e3 * o.result.metrics.max_abs_e_y_m, 1e3 * o.result.metrics.max_abs_e_z_m,
        o.result.metrics.max_abs_e_psi_deg, o.result.metrics.max_abs_phi_deg,
        o.result.metrics.max_thruster_force_N);
  }
  ASSERT_EQ(m.size(), 5u);
  // Peak errors of E within about twice the measured ones (mm: H_p 4.02 / 4.90 / 4.00, H_r
  // 5.43 / 5.17 / 3.10, LOS 8.83 / 11.81 / 1.05, SMC 7.89 / 7.28 / 0.05; README "Results").
  const std::map<std::string, std::array<double, 3>> bound_mm = {{"H_p", {8.0, 10.0, 8.0}},
                                                                 {"H_r", {11.0, 10.5, 6.2}},
                                                                 {"LOS", {17.7, 23.6, 2.1}},
                                                                 {"SMC", {15.8, 14.6, 0.1}}};
  for (const auto& [label, bound] : bound_mm) {
    // An init-capture: clang 14 cannot capture a structured binding (C++20 allows it).
    const StudyRunOutcome& o =
        *std::find_if(r.runs.begin(), r.runs.end(),
                      [&wanted = label](const auto& x) { return x.label == wanted; });
    EXPECT_TRUE(o.finished()) << label << ": " << o.message;
    EXPECT_DOUBLE_EQ(m[label].sim_time_s, 157.7) << label;
    EXPECT_LT(1e3 * m[label].max_abs_e_x_m, bound[0]) << label;
    EXPECT_LT(1e3 * m[label].max_abs_e_y_m, bound[1]) << label;
    EXPECT_LT(1e3 * m[label].max_abs_e_z_m, bound[2]) << label;
  }
  // Without H the lateral error of E is not corrected: it leaves the 10 cm band by far.
  EXPECT_GT(m["no-H"].max_abs_e_y_m, 1.0);

  auto peak_position = [&](const char* label) {
    return std::max({m[label].max_abs_e_x_m, m[label].max_abs_e_y_m, m[label].max_abs_e_z_m});
  };
  const double ratio = peak_position("H_r") / peak_position("H_p");
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 2.0);
  EXPECT_GE(m["H_r"].max_abs_e_psi_deg, 5.0 * m["H_p"].max_abs_e_psi_deg);
  const double yaw[3] = {m["H_r"].max_abs_e_psi_deg, m["LOS"].max_abs_e_psi_deg,
                         m["SMC"].max_abs_e_psi_deg};
  EXPECT_LE(*std::max_element(yaw, yaw + 3), 3.0 * *std::min_element(yaw, yaw + 3));
}

}  // namespace
}  // namespace handy::io
