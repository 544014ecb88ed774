#include "handy/io/run_override.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace handy::io {
namespace {

const std::vector<RunOverride> kOverrides = {{"name=x", "name"},
                                             {"controller={kind: los}", "set"},
                                             {"controller.K=[1, 2]", "grid.controller.K"},
                                             {"trajectory.speed=0.3", "runs[0].set"},
                                             {"controller.K=[3, 4]", "--set"}};

TEST(OverrideOf, TheLastOverrideWhoseKeyCoversTheErrorsKey) {
  EXPECT_EQ(OverrideOf(kOverrides, "controller.K"), 4u);          // the last one applied wins
  EXPECT_EQ(OverrideOf(kOverrides, "controller.K[1]"), 4u);       // an element of it
  EXPECT_EQ(OverrideOf(kOverrides, "controller.lookahead"), 1u);  // under the section's override
  EXPECT_EQ(OverrideOf(kOverrides, "trajectory.speed"), 3u);
  EXPECT_EQ(OverrideOf(kOverrides, "trajectory.speed_x"), std::nullopt);  // longer, not a child
  EXPECT_EQ(OverrideOf(kOverrides, "simulation.dt"), std::nullopt);
  EXPECT_EQ(OverrideOf({}, "controller.K"), std::nullopt);
}

TEST(RunOverride, TextsKeepTheOrderTheyApply) {
  EXPECT_EQ(OverrideTexts(kOverrides),
            (std::vector<std::string>{"name=x", "controller={kind: los}", "controller.K=[1, 2]",
                                      "trajectory.speed=0.3", "controller.K=[3, 4]"}));
}

TEST(RunOverride, ReproducingTextsLeaveOutOnlyTheName) {
  EXPECT_EQ(ReproducingTexts(kOverrides),
            (std::vector<std::string>{"controller={kind: los}", "controller.K=[1, 2]",
                                      "trajectory.speed=0.3", "controller.K=[3, 4]"}));
  // The origin decides, not the text: an override of `name` from the command line stays.
  EXPECT_EQ(ReproducingTexts({{"name=a", "name"}, {"name=b", "--set"}}),
            (std::vector<std::string>{"name=b"}));
  EXPECT_TRUE(RunOverride({"name=a", "name"}).SetsName());
  EXPECT_FALSE(RunOverride({"name=a", "set"}).SetsName());
}

}  // namespace
}  // namespace handy::io
