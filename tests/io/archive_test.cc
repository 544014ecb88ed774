// The YAML archives of the field lists (include/handy/io/archive.h): what is read is what is
// written (every field, bit for bit), absent keys keep the struct's defaults, bad values name
// the key and the spec, and every key of the lists (and every metric) is documented in
// docs/configuration.md, so that a later key cannot go undocumented.
#include "handy/io/archive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>

#include "handy/common/angles.h"
#include "handy/io/controller_config.h"
#include "handy/io/scenario.h"
#include "handy/sim/metrics.h"

namespace handy::io {
namespace {

std::shared_ptr<const YamlSource> Source() {
  auto s = std::make_shared<YamlSource>();
  s->file = "f.yaml";
  return s;
}

template <class T>
T Read(const std::string& yaml, T value = {}) {
  YamlReader r(YAML::Load(yaml), Source());
  ReadFields(r, &value);
  r.Done();
  return value;
}

template <class T>
std::string ErrorOf(const std::string& yaml) {
  try {
    Read<T>(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Archive, EmptyMapKeepsTheDefaults) {
  EXPECT_EQ(EmitYaml(FieldsToYaml(Read<LosParams>("{}"))), EmitYaml(FieldsToYaml(LosParams{})));
  EXPECT_EQ(EmitYaml(FieldsToYaml(Read<SmcParams>("{}"))), EmitYaml(FieldsToYaml(SmcParams{})));
}

TEST(Archive, EveryLosFieldReadsBackBitForBit) {
  LosParams p;
  p.tracking_point = Vector3(0.1, -0.2, 0.3);
  p.guidance.lookahead = 0.1 + 0.2;  // not a short decimal
  p.guidance.vertical_lookahead = 1.0 / 3.0;
  p.guidance.speed_gain = 0.01;
  p.guidance.speed_lookahead = 0.7;
  p.guidance.measured_crab = false;
  p.guidance.integral = LosIntegral::kAdaptive;
  p.guidance.ilos_gain = 0.03;
  p.guidance.alos_gain = 0.5;
  p.guidance.alos_bound = 0.2;
  p.guidance.vertical_integral_gain = 0.04;
  p.guidance.min_speed = 0.12;
  p.guidance.max_speed = 0.35;
  p.surge_bandwidth = 1.1;
  p.surge_integral = 0.0;
  p.heave_bandwidth = 0.9;
  p.heave_integral = 0.08;
  p.roll_bandwidth = 1.4;
  p.roll_damping = 0.8;
  p.yaw_bandwidth = 1.8;
  p.yaw_damping = 0.9;
  const std::string text = "\n" + EmitYaml(FieldsToYaml(p));
  const LosParams q = Read<LosParams>(text);
  EXPECT_EQ("\n" + EmitYaml(FieldsToYaml(q)), text);
  EXPECT_EQ(q.guidance.lookahead, 0.1 + 0.2);
  EXPECT_EQ(q.guidance.vertical_lookahead, 1.0 / 3.0);
  EXPECT_EQ(q.guidance.integral, LosIntegral::kAdaptive);
  EXPECT_FALSE(q.guidance.measured_crab);
  EXPECT_EQ(q.tracking_point, p.tracking_point);
  EXPECT_EQ(q.yaw_damping, 0.9);
  // Every key of the list is in the text, in list order.
  const std::vector<std::string> names = FieldNames<LosParams>();
  ASSERT_EQ(names.size(), 21u);
  size_t at = 0;
  for (const std::string& n : names) {
    const size_t found = text.find("\n" + n + ":");
    EXPECT_NE(found, std::string::npos) << n;
    EXPECT_GE(found, at) << n;
    at = found;
  }
}

TEST(Archive, SmcChannelsAndAutoReadBack) {
  SmcParams p;
  p.yaw_cv = 0.0;
  p.reaching_gain = Eigen::Vector4d(0.05, 0.06, 0.2, 0.3);
  YAML::Node n = FieldsToYaml(p);
  EXPECT_EQ(n["yaw_cv"].Scalar(), "auto");
  EXPECT_EQ(n["reaching_gain"]["roll"].Scalar(), "0.2");
  const SmcParams q = Read<SmcParams>(EmitYaml(n));
  EXPECT_EQ(q.reaching_gain, p.reaching_gain);
  EXPECT_EQ(q.yaw_cv, 0.0);
  EXPECT_EQ(Read<SmcParams>("yaw_cv: 3").yaw_cv, 3.0);
}

TEST(Archive, BadValuesNameTheKeyAndTheSpec) {
  EXPECT_EQ(ErrorOf<LosParams>("lookahead: -1"),
            "f.yaml: lookahead: expected a number > 0 [m], got -1");
  EXPECT_EQ(ErrorOf<LosParams>("integral: pid"),
            "f.yaml: integral: expected one of none | ilos | alos, got pid");
  EXPECT_EQ(ErrorOf<LosParams>("tracking_point: [0, 0]"),
            "f.yaml: tracking_point: expected a list of 3 numbers [m], got a list of 2 items");
  EXPECT_EQ(ErrorOf<SmcParams>("reaching_gain: {surge: 0}"),
            "f.yaml: reaching_gain.surge: expected a number > 0 [m/s^2], got 0");
  EXPECT_EQ(ErrorOf<SeabedScanParams>("rails: 0"),
            "f.yaml: rails: expected an integer >= 1, got 0");
  EXPECT_EQ(ErrorOf<SeabedScanParams>("first_turn: left"),
            "f.yaml: first_turn: expected one of starboard | port, got left");
  // An unknown key lists exactly the list's keys.
  const std::string unknown = ErrorOf<StraightLineParams>("rails: 3");
  EXPECT_EQ(unknown,
            "f.yaml: rails: unknown key (valid keys at the top level: length, speed, depth, "
            "start, heading_deg, ramp_time)");
}

TEST(Archive, VariantSectionsPickTheirKindAndRefuseAMovedKey) {
  const Scenario s = [] {
    Scenario x;
    YamlReader r(YAML::Load("controller: {kind: los, lookahead: 0.5}\n"
                            "trajectory: {kind: straight_line, length: 5}"),
                 Source());
    // Only the two variant sections: read them as Scenario::Serialize does.
    YamlReadArchive a(r);
    a.Visit("controller", &x.controller, kControllerKinds);
    a.Visit("trajectory", &x.trajectory, kTrajectoryKinds);
    return x;
  }();
  EXPECT_EQ(std::get<LosParams>(s.controller).guidance.lookahead, 0.5);
  EXPECT_EQ(std::get<StraightLineParams>(s.trajectory).length, 5.0);
  const YAML::Node n = VariantFieldsToYaml(s.controller, kControllerKinds);
  EXPECT_EQ(n.begin()->first.Scalar(), "kind");  // kind first
  EXPECT_EQ(n["kind"].Scalar(), "los");

  YamlReader r(YAML::Load("kind: open_loop\nforces: [1, 2, 3, 4]\ntracking_point: [0, 0, 0]"),
               Source(), "controller");
  ControllerConfig c;
  try {
    ReadVariantFields(r, &c, kControllerKinds);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.yaml: controller.tracking_point: moved: the point whose errors the run logs "
              "is now simulation.tracking_point");
  }
}

// An angle is kept in radians and written in degrees; the text written reads back to the same
// radians for any value the file could have held.
TEST(Archive, DegreesReadBackToTheSameRadians) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> deg(-720.0, 720.0);
  for (int i = 0; i < 20000; ++i) {
    const double rad = Rad(deg(gen));
    const double written = DegreesReadingBackTo(rad);
    ASSERT_EQ(Rad(written), rad) << i;
    ASSERT_LE(std::abs(written - Deg(rad)), 1e-12 * std::max(1.0, std::abs(written)));
  }
  SeabedScanParams p;
  p.heading = Rad(33.3);
  const SeabedScanParams q = Read<SeabedScanParams>(EmitYaml(FieldsToYaml(p)));
  EXPECT_EQ(q.heading, p.heading);
  EXPECT_EQ(FieldsToYaml(p)["heading_deg"].Scalar(), "33.3");
}

TEST(Archive, HandyInnerLoopBoundedAndBlendReadBackBitForBit) {
  HandyConfig c;
  c.solution.freed(kRoll) = 1.0;
  HandyControllerParams& p = c.params;
  p.inner_loop = InnerLoop::kSuperTwisting;
  p.sliding_mode.gain << 0.1, 0.2, 0.3, 1.0 / 3.0, 0.5, 0.6;
  p.super_twisting.alpha = Vector6::Constant(0.1 + 0.2);
  p.super_twisting.alpha_min = Vector6::Constant(0.3);
  p.super_twisting.lambda(4) = 1e-9;
  p.bounded.angle = Rad(17.3);
  p.bounded.correction_speed = 0.07;
  p.bounded.barrier_rate = 3.5;
  c.blend.policy = BlendMode::kBalance;
  c.blend.params.second = DofMask::Zero();
  c.blend.params.second(kPitch) = 1.0;
  c.blend.params.integration = BlendIntegration::kIndependent;
  c.blend.params.weight = 0.65;
  c.blend.params.weight_rate = std::numeric_limits<double>::infinity();
  c.blend.params.bound_second = Rad(4.4);
  c.blend.params.sway_gain = -1.0 / 7.0;
  const HandyConfig q = Read<HandyConfig>(EmitYaml(FieldsToYaml(c)));
  EXPECT_EQ(EmitYaml(FieldsToYaml(q)), EmitYaml(FieldsToYaml(c)));
  EXPECT_EQ(q.params.inner_loop, InnerLoop::kSuperTwisting);
  EXPECT_EQ(q.params.sliding_mode.gain, p.sliding_mode.gain);
  EXPECT_EQ(q.params.super_twisting.alpha, p.super_twisting.alpha);
  EXPECT_EQ(q.params.super_twisting.lambda, p.super_twisting.lambda);
  EXPECT_EQ(q.params.bounded.angle, p.bounded.angle);
  EXPECT_EQ(q.params.bounded.correction_speed, 0.07);
  EXPECT_EQ(q.params.bounded.barrier_rate, 3.5);
  EXPECT_EQ(q.blend.policy, BlendMode::kBalance);
  EXPECT_EQ(q.blend.params.second, c.blend.params.second);
  EXPECT_EQ(q.blend.params.integration, BlendIntegration::kIndependent);
  EXPECT_EQ(q.blend.params.weight, 0.65);
  EXPECT_EQ(q.blend.params.weight_rate, c.blend.params.weight_rate);
  EXPECT_EQ(q.blend.params.bound_second, c.blend.params.bound_second);
  EXPECT_EQ(q.blend.params.sway_gain, c.blend.params.sway_gain);
  // The keys as the files spell them.
  const YAML::Node n = FieldsToYaml(c);
  EXPECT_EQ(n["inner_loop"].Scalar(), "super_twisting");
  EXPECT_EQ(n["bounded"]["angle_deg"].Scalar(), "17.3");
  EXPECT_EQ(n["blend"]["policy"].Scalar(), "balance");
  EXPECT_EQ(n["blend"]["bound_second_deg"].Scalar(), "4.4");
}

TEST(Archive, AnAbsentDegreesKeyKeepsItsDefaultExactly) {
  // An angle default kept in radians is not converted to degrees and back (which may move it
  // by an ulp) when its section is given without it.
  HandyConfig c;
  c.blend.params.bound_first = std::nextafter(Rad(10.0), 1.0);
  c.params.bounded.angle = std::nextafter(Rad(10.0), 1.0);
  ASSERT_NE(Rad(Deg(c.blend.params.bound_first)), c.blend.params.bound_first);  // the case
  const HandyConfig q = Read<HandyConfig>(
      "{solution: roll, blend: {policy: balance}, bounded: {correction_speed: 0.1}}", c);
  EXPECT_EQ(q.blend.params.bound_first, c.blend.params.bound_first);
  EXPECT_EQ(q.params.bounded.angle, c.params.bounded.angle);
  EXPECT_EQ(Read<HandyConfig>("{solution: roll, blend: {}}").blend.params.bound_second,
            BlendParams{}.bound_second);
}

TEST(Archive, HandyExtrasRefuseBadValuesNamingTheKey) {
  EXPECT_NE(ErrorOf<HandyConfig>("{solution: roll, inner_loop: pid}").find("f.yaml: inner_loop"),
            std::string::npos);
  EXPECT_NE(ErrorOf<HandyConfig>("{solution: roll, sliding_mode: {boundary_layer: 0}}")
                .find("sliding_mode.boundary_layer"),
            std::string::npos);
  EXPECT_NE(ErrorOf<HandyConfig>("{solution: roll, bounded: {angle_deg: -1}}")
                .find("bounded.angle_deg: expected a number >= 0 [deg]"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf<HandyConfig>("{solution: roll, blend: {policy: sometimes}}").find("blend.policy"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf<HandyConfig>("{solution: roll, blend: {weight_rate: 0}}").find("blend.weight_rate"),
      std::string::npos);
  EXPECT_NE(ErrorOf<HandyConfig>("{solution: roll, blend: {gain: 1}}").find("unknown key"),
            std::string::npos);
}

// ---- every key documented -----------------------------------------------------------------

/// The table rows of docs/configuration.md, with `a_{x,y,z}_b` spelled out.
std::string DocumentedRows() {
  std::ifstream in(std::string(HANDY_SOURCE_DIR) + "/docs/configuration.md");
  std::string rows, line;
  const std::regex braces(R"(([A-Za-z0-9_.\[\]]*)\{([a-z]+(?:,[a-z]+)+)\}([A-Za-z0-9_]*))");
  while (std::getline(in, line)) {
    std::smatch m;
    while (std::regex_search(line, m, braces)) {
      std::string expanded;
      std::stringstream alternatives(m[2].str());
      for (std::string a; std::getline(alternatives, a, ',');)
        expanded += "`" + m[1].str() + a + m[3].str() + "` ";
      line = m.prefix().str() + expanded + m.suffix().str();
    }
    rows += line + "\n";
  }
  return rows;
}

/// A dotted key is documented when the docs name it in backticks in a table row: whole
/// ("simulation.dt"), or, in the tables of the sections of several kinds (controller,
/// trajectory), without the section ("lookahead"); a component of a map (reaching_gain.surge)
/// in the row of its map.
bool Documented(const std::string& rows, const std::string& key) {
  if (rows.find("`" + key + "`") != std::string::npos) return true;
  const size_t dot = key.find('.');
  if (dot == std::string::npos) return false;
  const std::string section = key.substr(0, dot), rest = key.substr(dot + 1);
  if (section != "controller" && section != "trajectory") return false;
  if (rows.find("`" + rest + "`") != std::string::npos) return true;
  const size_t last = rest.rfind('.');
  if (last == std::string::npos) return false;
  const std::string map = rest.substr(0, last), component = rest.substr(last + 1);
  std::stringstream lines(rows);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("`" + map + "`") != std::string::npos &&
        line.find(component) != std::string::npos)
      return true;
  }
  return false;
}

TEST(Archive, EveryFieldOfTheListsIsDocumented) {
  const std::string rows = DocumentedRows();
  ASSERT_GT(rows.size(), 1000u);
  std::vector<std::string> keys = FieldNames<Scenario>();
  EXPECT_GT(keys.size(), 60u);
  for (const std::string& key : keys) EXPECT_TRUE(Documented(rows, key)) << key;
  for (const MetricField& f : kMetricFields)
    EXPECT_NE(rows.find("`" + std::string(f.key) + "`"), std::string::npos) << f.key;
  // The check itself: a key nobody documented is found.
  EXPECT_FALSE(Documented(rows, "controller.undocumented_gain"));
  EXPECT_FALSE(Documented(rows, "simulation.tracking"));
}

}  // namespace
}  // namespace handy::io
