// The field lists' validator (include/handy/common/field.h): every check comes from the spec of
// the field, errors name the field in the core's own words, and numbers are printed by fmt in
// the shortest text that reads back (not std::to_string's six decimals).
#include "handy/common/field.h"

#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <string>

#include "handy/control/los_controller.h"
#include "handy/control/sliding_mode_controller.h"

namespace handy {
namespace {

struct Inner {
  double gain = 1.0;
  template <class A>
  void Serialize(A* a) {
    a->Visit("gain", &gain, Positive("1/s"));
  }
};

enum class Mode { kA, kB };
constexpr std::array<Choice<Mode>, 2> kModes = {{{Mode::kA, "a"}, {Mode::kB, "b"}}};

struct Example {
  double positive = 1.0;
  double non_negative = 0.0;
  double automatic = 0.0;  // 0 stands for "auto"
  Vector3 point = Vector3::Zero();
  std::optional<double> maybe;
  int count = 1;
  Mode mode = Mode::kA;
  DofMask task = DofMask::Ones();
  Eigen::Vector4d channels = Eigen::Vector4d::Ones();
  Inner inner;
  std::vector<Inner> items = {Inner{}, Inner{}};
  template <class A>
  void Serialize(A* a) {
    a->Visit("positive", &positive, Positive("m"));
    a->Visit("non_negative", &non_negative, NonNegative("s"));
    a->Visit("automatic", &automatic, Positive("m").OrWord("auto"));
    a->Visit("point", &point, Finite("m"));
    a->Visit("maybe", &maybe, Positive("s").OrWord("auto"));
    a->Visit("count", &count, AtLeast(1));
    a->Visit("mode", &mode, kModes);
    a->Visit("task", &task, kDofList);
    a->Visit("channels", &channels,
             Components<4>{{"a", "b", "c", "d"}, {"", "", "", ""}, Sign::kPositive});
    a->Visit("inner", &inner);
    a->Visit("items", &items, ListSize{1, 3});
  }
};

std::string KeyOf(const Example& e) {
  try {
    ValidateFields(e);
  } catch (const ConfigError& error) {
    return error.key() + ": " + error.message();
  }
  return "valid";
}

TEST(FieldValidator, EveryKindOfFieldIsCheckedAndNamed) {
  EXPECT_EQ(KeyOf(Example{}), "valid");
  Example e;
  e.positive = 0.0;
  EXPECT_EQ(KeyOf(e), "positive: expected a number > 0 [m], got 0");
  e = {};
  e.non_negative = -1e-9;  // std::to_string would print -0.000000
  EXPECT_EQ(KeyOf(e), "non_negative: expected a number >= 0 [s], got -1e-09");
  e = {};
  e.automatic = -2.0;
  EXPECT_EQ(KeyOf(e), "automatic: expected a number > 0 [m] or auto, got -2");
  e = {};
  e.point(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(KeyOf(e), "point[2]: expected a finite number [m], got nan");
  e = {};
  e.maybe = 0.0;
  EXPECT_EQ(KeyOf(e), "maybe: expected a number > 0 [s] or auto, got 0");
  e.maybe.reset();
  EXPECT_EQ(KeyOf(e), "valid");
  e = {};
  e.count = 0;
  EXPECT_EQ(KeyOf(e), "count: expected an integer >= 1, got 0");
  e = {};
  e.mode = static_cast<Mode>(7);
  EXPECT_EQ(KeyOf(e), "mode: expected one of a | b, got another value");
  e = {};
  e.task(1) = 0.5;
  EXPECT_EQ(KeyOf(e), "task: a DOF mask holds only 0 or 1, got 0.5");
  e = {};
  e.channels(2) = 0.0;
  EXPECT_EQ(KeyOf(e), "channels.c: expected a number > 0, got 0");
  e = {};
  e.inner.gain = -1.0;
  EXPECT_EQ(KeyOf(e), "inner.gain: expected a number > 0 [1/s], got -1");
  e = {};
  e.items[1].gain = 0.0;
  EXPECT_EQ(KeyOf(e), "items[1].gain: expected a number > 0 [1/s], got 0");
  e.items.clear();
  EXPECT_EQ(KeyOf(e), "items: expected 1 to 3 items, got 0");
}

TEST(FieldValidator, InfinityOnlyWhereAllowed) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Finite("N").Accepts(inf));
  EXPECT_TRUE(Finite("N").AllowInfinite().Accepts(-inf));
  EXPECT_FALSE(Finite("N").AllowInfinite().Accepts(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(Finite("N").AllowInfinite().Describe(), "a number [N]");
  EXPECT_EQ(NonPositive("").Describe(), "a number <= 0");
  EXPECT_FALSE(NonPositive("").Accepts(1e-300));
}

// The core's own checks are the lists': a bad LOS or SMC parameter is named as its field.
TEST(FieldValidator, CoreParamsAreCheckedFromTheirLists) {
  LosParams los;
  los.guidance.speed_lookahead = 0.0;
  try {
    ValidateLosParams(los);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "speed_lookahead");
    EXPECT_EQ(e.message(), "expected a number > 0 [m], got 0");
  }
  los = {};
  los.roll_damping = -0.5;
  EXPECT_THROW(ValidateLosParams(los), ConfigError);
  SmcParams smc;
  smc.reaching_gain(3) = 0.0;
  try {
    ValidateSmcParams(smc);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "reaching_gain.yaw");
  }
  smc = {};
  smc.yaw_cv = 0.0;  // auto
  EXPECT_NO_THROW(ValidateSmcParams(smc));
}

}  // namespace
}  // namespace handy
