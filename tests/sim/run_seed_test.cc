// The seeds of a batch's runs: reproducible, different for every run and every scenario seed,
// pinned (a change of the derivation would silently change every recorded sweep), and giving
// the runs' sensors different noise.
#include "handy/sim/run_seed.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <unordered_set>

#include "handy/sim/sensors.h"

namespace handy {
namespace {

TEST(RunSeed, ReproducibleAndDifferentForEveryRunAndSeed) {
  std::unordered_set<std::uint64_t> seen;
  for (std::uint64_t seed : {std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{1} << 32}) {
    for (std::uint64_t i = 0; i < 10000; ++i) {
      const std::uint64_t s = RunSeed(seed, i);
      EXPECT_EQ(s, RunSeed(seed, i));
      EXPECT_TRUE(seen.insert(s).second) << "seed " << seed << " run " << i;
    }
  }
  // The high halves count: seed 1 and 2^32 + 1, run 0 and run 2^32 differ.
  EXPECT_NE(RunSeed(1, 0), RunSeed((std::uint64_t{1} << 32) + 1, 0));
  EXPECT_NE(RunSeed(1, 0), RunSeed(1, std::uint64_t{1} << 32));
}

TEST(RunSeed, TheDerivationIsPinned) {
  // std::seed_seq's algorithm is the standard's: these values hold on every platform.
  EXPECT_EQ(RunSeed(1, 0), UINT64_C(11738022696982120647));
  EXPECT_EQ(RunSeed(1, 1), UINT64_C(6037578130990696148));
  EXPECT_EQ(RunSeed(12345, 7), UINT64_C(18279789279189155759));
}

TEST(RunSeed, RunsGetDifferentNoise) {
  SensorConfig c;
  c.eta_sigma.setConstant(0.01);
  c.seed = RunSeed(5, 0);
  Sensors a(c);
  c.seed = RunSeed(5, 1);
  Sensors b(c);
  const Vector6 zero = Vector6::Zero();
  int same = 0;
  for (int k = 0; k < 100; ++k) {
    const Vector6 ea = a.Measure(zero, zero).eta, eb = b.Measure(zero, zero).eta;
    for (int i = 0; i < 6; ++i) same += ea(i) == eb(i) ? 1 : 0;
  }
  EXPECT_EQ(same, 0);
}

}  // namespace
}  // namespace handy
