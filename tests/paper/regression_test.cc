// Regression: the paper's scenarios through the loader, builder and RunScenario, with their
// metrics pinned. The plant, controller and integrator are deterministic, so these numbers
// move only when the model, the controller, the trajectory or the files change.
//
// To regenerate: run `handy run scenarios/<name>.yaml --force` for each row and copy the
// values from out/<name>/metrics.json (the column order is the Metrics struct's). Any change
// of these numbers must be explained in the commit that makes it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "handy/io/run.h"

namespace handy::io {
namespace {

struct Pinned {
  const char* scenario;
  long steps;
  // max |e| x, y, z [m]; rms e x, y, z [m]; max |e_psi|, |phi|, |theta| [deg]; max thrust [N];
  // effort [N^2 s]; final e x, y, z [m]; final e_psi [deg].
  double v[15];
};

constexpr Pinned kPinned[] = {
    {"paper-hp",
     15770,
     {0.004019481376912992, 0.004901261856985251, 0.003997969867595819, 0.0016592076697143387,
      0.0013092806244078522, 0.0017506864636330057, 0.44448105596313847, 18.705162555306504,
      8.098180762446674, 8.552634095383086, 3299.432326854041, 0.002736108633818901,
      -0.0011530151336023309, -0.0030665544407377787, -0.021408184378657144}},
    {"paper-hr",
     15770,
     {0.00542590458650416, 0.00516769983618115, 0.003098777040981382, 0.0017986681178804905,
      0.0010734713851223516, 0.0017049855861414537, 15.02091624262578, 1.139389593469095,
      7.523334830668428, 3.803411155312776, 3131.6737120977064, 0.0023031899823973134,
      -4.190717218577333e-06, -0.0021302682197323897, 0.9930156960921375}},
    {"parallel-convergence",
     6000,
     {2.632336482122355e-08, 0.5, 2.7889092368837964e-08, 4.381208944460228e-09, 0.5,
      4.640716028361766e-09, 0.0, 0.0, 0.0001080210736688788, 3.04500319375387, 1161.4107079494197,
      2.632336482122355e-08, -0.5, -2.7889092368837964e-08, 0.0}},
};

/// The shipped scenario run once per test program (both tests read the same run).
const RunResult& RunShipped(const std::string& scenario) {
  static std::map<std::string, RunResult> runs;
  auto it = runs.find(scenario);
  if (it == runs.end()) {
    it = runs.emplace(scenario, RunScenario(LoadScenario(std::string(HANDY_SOURCE_DIR) +
                                                         "/scenarios/" + scenario + ".yaml")))
             .first;
  }
  return it->second;
}

class Regression : public ::testing::TestWithParam<Pinned> {};

TEST_P(Regression, MetricsArePinned) {
  const Pinned& p = GetParam();
  const RunResult& r = RunShipped(p.scenario);
  ASSERT_TRUE(r.finished()) << r.message;
  const Metrics& m = r.metrics;
  EXPECT_EQ(m.steps, p.steps);
  const double got[15] = {m.max_abs_e_x_m,     m.max_abs_e_y_m,
                          m.max_abs_e_z_m,     m.rms_e_x_m,
                          m.rms_e_y_m,         m.rms_e_z_m,
                          m.max_abs_e_psi_deg, m.max_abs_phi_deg,
                          m.max_abs_theta_deg, m.max_thruster_force_N,
                          m.thrust_effort_N2s, m.final_e_x_m,
                          m.final_e_y_m,       m.final_e_z_m,
                          m.final_e_psi_deg};
  const char* names[15] = {"max_abs_e_x_m",     "max_abs_e_y_m",
                           "max_abs_e_z_m",     "rms_e_x_m",
                           "rms_e_y_m",         "rms_e_z_m",
                           "max_abs_e_psi_deg", "max_abs_phi_deg",
                           "max_abs_theta_deg", "max_thruster_force_N",
                           "thrust_effort_N2s", "final_e_x_m",
                           "final_e_y_m",       "final_e_z_m",
                           "final_e_psi_deg"};
  for (int i = 0; i < 15; ++i) {
    // Relative 1e-6, with a floor for the values that are numerical zeros (~1e-8 m).
    EXPECT_NEAR(got[i], p.v[i], std::max(1e-6 * std::abs(p.v[i]), 1e-10)) << names[i];
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, Regression, ::testing::ValuesIn(kPinned),
                         [](const auto& test_info) {
                           std::string n = test_info.param.scenario;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// The paper's claims the pinned runs carry (docs/conventions.md section 4), checked on the
// computed metrics: both solutions keep E within 6 mm, H_r turns up to ~15 deg in yaw while
// H_p rolls ~19 deg, thrust under 10 N; without H the lateral error stays at 0.5 m while the
// others converge.
TEST(Regression, RunsShowThePaperBehaviour) {
  for (const Pinned& p : kPinned) {
    SCOPED_TRACE(p.scenario);
    const std::string s = p.scenario;
    const RunResult& r = RunShipped(s);
    ASSERT_TRUE(r.finished()) << r.message;
    const Metrics& m = r.metrics;
    if (s == "parallel-convergence") {
      EXPECT_NEAR(m.max_abs_e_y_m, 0.5, 1e-12);  // never corrected (section 3.2)
      EXPECT_NEAR(m.final_e_y_m, -0.5, 1e-12);
      EXPECT_LT(std::abs(m.final_e_x_m), 1e-6);  // while surge and heave converge
      EXPECT_LT(std::abs(m.final_e_z_m), 1e-6);
      continue;
    }
    EXPECT_LT(m.max_abs_e_x_m, 0.006);
    EXPECT_LT(m.max_abs_e_y_m, 0.006);
    EXPECT_LT(m.max_abs_e_z_m, 0.006);
    EXPECT_LT(m.max_thruster_force_N, 10.0);
    if (s == "paper-hp") {
      EXPECT_LT(m.max_abs_e_psi_deg, 1.0);
      EXPECT_GT(m.max_abs_phi_deg, 15.0);
    } else {
      EXPECT_GT(m.max_abs_e_psi_deg, 10.0);
      EXPECT_LT(m.max_abs_phi_deg, 2.0);
    }
  }
}

}  // namespace
}  // namespace handy::io
