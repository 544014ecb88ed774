// The sensors: Gaussian noise with the configured standard deviation per DOF (statistics over
// 10^5 samples), reproducible from the seed, different across seeds, a delay of whole control
// periods, and bad values refused by key.
#include "handy/sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "handy/common/error.h"

namespace handy {
namespace {

SensorConfig Noisy(std::uint64_t seed = 7) {
  SensorConfig c;
  c.eta_sigma << 0.01, 0.02, 0.005, 0.001, 0.002, 0.003;
  c.nu_sigma << 0.05, 0.0, 0.01, 0.004, 0.0, 0.006;  // two DOFs without noise
  c.seed = seed;
  return c;
}

TEST(Sensors, NoiseHasTheConfiguredMeanAndStandardDeviationPerDof) {
  const SensorConfig c = Noisy();
  Sensors sensors(c);
  const int n = 100000;
  Eigen::Matrix<double, 12, 1> sum = Eigen::Matrix<double, 12, 1>::Zero(), sum_sq = sum;
  Vector6 eta, nu;
  eta << 1.0, -2.0, 3.0, 0.1, -0.2, 0.3;
  nu << 0.25, 0.0, -0.01, 0.0, 0.02, 0.0;
  for (int k = 0; k < n; ++k) {
    const Measurement& m = sensors.Measure(eta, nu);
    Eigen::Matrix<double, 12, 1> e;
    e << m.eta - eta, m.nu - nu;
    sum += e;
    sum_sq += e.cwiseAbs2();
  }
  Eigen::Matrix<double, 12, 1> sigma;
  sigma << c.eta_sigma, c.nu_sigma;
  for (int i = 0; i < 12; ++i) {
    SCOPED_TRACE("DOF " + std::to_string(i));
    const double mean = sum(i) / n;
    const double sd = std::sqrt(sum_sq(i) / n - mean * mean);
    if (sigma(i) == 0.0) {
      EXPECT_EQ(sum_sq(i), 0.0);  // no noise: the true value, exactly
      continue;
    }
    EXPECT_LT(std::abs(mean), 3.0 * sigma(i) / std::sqrt(n));
    EXPECT_LT(std::abs(sd - sigma(i)), 3.0 * sigma(i) / std::sqrt(2.0 * n));
  }
}

std::vector<double> Draws(const SensorConfig& c, int n) {
  Sensors sensors(c);
  std::vector<double> out;
  for (int k = 0; k < n; ++k) {
    const Measurement& m = sensors.Measure(Vector6::Zero(), Vector6::Zero());
    for (int i = 0; i < 6; ++i) out.push_back(m.eta(i)), out.push_back(m.nu(i));
  }
  return out;
}

TEST(Sensors, SameSeedSameNoiseDifferentSeedsDiffer) {
  const std::vector<double> a = Draws(Noisy(7), 500), b = Draws(Noisy(7), 500);
  EXPECT_EQ(a, b);
  const std::vector<double> c = Draws(Noisy(8), 500);
  int same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += (a[i] == c[i] && a[i] != 0.0) ? 1 : 0;
  EXPECT_EQ(same, 0);
  // Reset restarts the sequence from the seed.
  Sensors s(Noisy(7));
  for (int k = 0; k < 10; ++k) s.Measure(Vector6::Zero(), Vector6::Zero());
  s.Reset();
  EXPECT_EQ(s.Measure(Vector6::Zero(), Vector6::Zero()).eta(0), a[0]);
}

TEST(Sensors, DelayGivesTheMeasurementOfKPeriodsBefore) {
  for (int delay : {0, 1, 3}) {
    SCOPED_TRACE("delay " + std::to_string(delay));
    SensorConfig c;
    c.delay = delay;
    Sensors sensors(c);
    for (int j = 0; j < 12; ++j) {
      const Vector6 eta = Vector6::Constant(j), nu = Vector6::Constant(-j);
      const Measurement& m = sensors.Measure(eta, nu);
      const int from = std::max(0, j - delay);  // before `delay` periods: the first one
      EXPECT_EQ(m.eta, Vector6::Constant(from)) << "j = " << j;
      EXPECT_EQ(m.nu, Vector6::Constant(-from)) << "j = " << j;
    }
  }
  SensorConfig c;
  EXPECT_FALSE(c.enabled());
  c.delay = 1;
  EXPECT_TRUE(c.enabled());
  EXPECT_TRUE(Noisy().enabled());
}

TEST(Sensors, BadValuesAreRefusedByKey) {
  const auto expect_key = [](const SensorConfig& c, const std::string& key) {
    try {
      Sensors s(c);
      ADD_FAILURE() << key << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key);
    }
  };
  SensorConfig c;
  c.eta_sigma(4) = -0.1;
  expect_key(c, "sensors.noise.eta[4]");
  c = SensorConfig();
  c.nu_sigma(0) = std::numeric_limits<double>::quiet_NaN();
  expect_key(c, "sensors.noise.nu[0]");
  c = SensorConfig();
  c.nu_sigma(5) = std::numeric_limits<double>::infinity();
  expect_key(c, "sensors.noise.nu[5]");
  c = SensorConfig();
  c.delay = -1;
  expect_key(c, "sensors.delay");
}

TEST(Sensors, ASigmaJustBelowZeroIsPrintedAsItIs) {
  SensorConfig c;
  c.eta_sigma(2) = -1e-9;
  try {
    Sensors s(c);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("got -1e-09"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handy
