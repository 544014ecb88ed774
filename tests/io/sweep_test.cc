// Sweep files and handy sweep: the grid expands to its cartesian product in order (the last
// key fastest); Monte Carlo draws are reproducible (same seed, same draws; another seed,
// other draws), lie within their bounds and depend only on the run index (not on --jobs);
// a row's overrides re-run with LoadScenario + RunScenario give its metrics bit for bit; a
// numerically failing variant is a failed row while the others finish; the summary's
// statistics are those of runs.csv; bad sweeps are refused before anything runs, naming the
// sweep file and the key, with exit code 2 and no output folder.
#include "handy/io/sweep.h"
#include "handy/io/builder.h"
#include "handy/io/output_folder.h"
#include "handy/io/sweep_report.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "testing/ci.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using handy::testing::ReadFile;
using handy::testing::RunCli;
using handy::testing::TempDir;
using handy::testing::WriteFile;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kBase = std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-hr.yaml";

/// A sweep of the paper task with H_r, cut to `duration` seconds so that the tests stay short.
std::string ShortSweep(const std::string& body, double duration = 2.0) {
  return fmt::format("name: short\nbase: {}\nset: {{simulation.duration: {}}}\n{}", kBase, duration,
                     body);
}

const std::string kMonteCarlo =
    "monte_carlo:\n"
    "  samples: 3\n"
    "  seed: 7\n"
    "  uniform:\n"
    "    initial.E_offset: [[-0.05, -0.04, -0.03], [0.05, 0.04, 0.03]]\n"
    "    environment.current.speed: [0.0, 0.05]\n";

/// runs.csv as rows of fields (RFC 4180: quoted fields may hold commas and "").
std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      field.clear();
      rows.push_back(row);
      row.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

/// The table by column name: column(name)[row].
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  explicit Table(const std::string& csv) {
    auto all = ParseCsv(csv);
    header = all.at(0);
    rows.assign(all.begin() + 1, all.end());
  }
  size_t Col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<size_t>(it - header.begin());
  }
  const std::string& At(size_t row, const std::string& name) const {
    return rows.at(row).at(Col(name));
  }
  double Num(size_t row, const std::string& name) const {
    return std::strtod(At(row, name).c_str(), nullptr);
  }
};

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) parts.push_back(item);
  return parts;
}

nlohmann::json ReadJson(const fs::path& file) { return nlohmann::json::parse(ReadFile(file)); }

// ---- the sweep file and its expansion -------------------------------------------------------

TEST(SweepFile, GridIsTheCartesianProductWithTheLastKeyFastest) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml",
      ShortSweep(
          "grid:\n  trajectory.speed: [0.15, 0.25, 0.35]\n  controller.solution: [roll, yaw]\n"));
  const Sweep sweep = LoadSweep(file, {"simulation.dt=0.02"});
  EXPECT_EQ(sweep.GridPoints(), 6u);
  EXPECT_EQ(sweep.SamplesPerPoint(), 1u);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  ASSERT_EQ(runs.size(), 6u);
  const char* speeds[] = {"0.15", "0.15", "0.25", "0.25", "0.35", "0.35"};
  const char* solutions[] = {"roll", "yaw", "roll", "yaw", "roll", "yaw"};
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].index, i);
    EXPECT_EQ(runs[i].point, i);
    EXPECT_EQ(runs[i].overrides,
              (std::vector<RunOverride>{
                  {fmt::format("name=short-{}", i), "name"},
                  {"simulation.duration=2", "set"},
                  {std::string("trajectory.speed=") + speeds[i], "grid.trajectory.speed"},
                  {std::string("controller.solution=") + solutions[i], "grid.controller.solution"},
                  {"simulation.dt=0.02", "--set"}}))
        << i;
    EXPECT_TRUE(runs[i].draws.empty());
  }
  // The overrides reach the scenario, the command line's last.
  const Scenario s = LoadScenario(sweep.base, OverrideTexts(runs[3].overrides));
  EXPECT_EQ(s.name, "short-3");
  EXPECT_DOUBLE_EQ(std::get<SeabedScanParams>(s.trajectory).speed, 0.25);
  EXPECT_EQ(ControllerSolutionName(s.controller), "yaw");
  EXPECT_DOUBLE_EQ(s.simulation.dt, 0.02);
  EXPECT_NO_THROW(ValidateSweep(sweep, runs));
}

TEST(SweepFile, SamplesRepeatEachGridPoint) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml",
      ShortSweep("grid:\n  trajectory.speed: [0.2, 0.3]\n  controller.solution: [roll, yaw]\n" +
                 kMonteCarlo));
  const std::vector<SweepRun> runs = ExpandSweep(LoadSweep(file));
  ASSERT_EQ(runs.size(), 12u);
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].point, i / 3);
    EXPECT_EQ(runs[i].sample, i % 3);
    EXPECT_EQ(runs[i].grid_choice, (std::vector<size_t>{i / 6, (i / 3) % 2}));
    ASSERT_EQ(runs[i].draws.size(), 4u);
    // name, set, two grid keys, two Monte Carlo keys.
    EXPECT_EQ(runs[i].overrides[4].origin, "monte_carlo.uniform.initial.E_offset");
    EXPECT_EQ(runs[i].overrides[5].origin, "monte_carlo.uniform.environment.current.speed");
  }
}

TEST(SweepDraws, ARangeWhoseWidthOverflowsStillDrawsInside) {
  SweepMonteCarlo mc;
  mc.samples = 1;
  mc.seed = 3;
  SweepUniform u;
  u.key = "environment.current.direction_deg";
  u.low = {-1e308, 0.0};
  u.high = {1e308, 1.0};  // high - low = inf for the first component
  u.is_list = true;
  mc.uniform = {u};
  size_t spread = 0;
  for (size_t i = 0; i < 200; ++i) {
    const std::vector<double> x = SweepDraws(mc, i);
    ASSERT_EQ(x.size(), 2u);
    ASSERT_TRUE(std::isfinite(x[0])) << i;
    EXPECT_GE(x[0], -1e308);
    EXPECT_LE(x[0], 1e308);
    if (std::abs(x[0]) > 1e306) ++spread;  // the draws cover the range, not a corner of it
    EXPECT_GE(x[1], 0.0);
    EXPECT_LE(x[1], 1.0);
  }
  EXPECT_GT(spread, 150u);
  // A range that does not overflow draws exactly what std::uniform_real_distribution draws.
  mc.uniform[0].low = {-1.0, 0.0};
  mc.uniform[0].high = {1.0, 1.0};
  std::seed_seq seq{3u, 0u, 7u, 0u};
  std::mt19937_64 gen(seq);
  std::uniform_real_distribution<double> d0(-1.0, 1.0), d1(0.0, 1.0);
  const double x0 = d0(gen), x1 = d1(gen);
  EXPECT_EQ(SweepDraws(mc, 7), (std::vector<double>{x0, x1}));
}

TEST(SweepDraws, SameSeedSameDrawsOtherSeedOtherDraws) {
  TempDir dir;
  auto sweep_with = [&](uint64_t seed, int samples) {
    const std::string text = ShortSweep(fmt::format(
        "monte_carlo:\n  samples: {}\n  seed: {}\n  uniform:\n"
        "    initial.E_offset: [[-0.05, -0.04, -0.03], [0.05, 0.04, 0.03]]\n"
        "    environment.current.speed: [0.0, 0.05]\n    trajectory.speed: [0.2, 0.2]\n",
        samples, seed));
    return LoadSweep(WriteFile(dir.path() / fmt::format("s{}-{}.yaml", seed, samples), text));
  };
  const std::vector<SweepRun> a = ExpandSweep(sweep_with(1, 200));
  const std::vector<SweepRun> b = ExpandSweep(sweep_with(1, 200));
  const std::vector<SweepRun> c = ExpandSweep(sweep_with(2, 200));
  const std::vector<SweepRun> longer = ExpandSweep(sweep_with(1, 300));
  ASSERT_EQ(a.size(), 200u);
  const double low[] = {-0.05, -0.04, -0.03, 0.0, 0.2};
  const double high[] = {0.05, 0.04, 0.03, 0.05, 0.2};
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].draws.size(), 5u);
    EXPECT_EQ(a[i].draws, b[i].draws) << i;  // bit for bit
    EXPECT_EQ(a[i].overrides, b[i].overrides) << i;
    EXPECT_EQ(a[i].draws, longer[i].draws) << i;  // a run's draw depends on its index only
    for (size_t k = 0; k < 5; ++k) {
      EXPECT_GE(a[i].draws[k], low[k]) << i << " " << k;
      EXPECT_LE(a[i].draws[k], high[k]) << i << " " << k;
      if (a[i].draws[k] != c[i].draws[k]) ++differing;
    }
    EXPECT_EQ(a[i].draws[4], 0.2);  // low == high: that value
    // The override texts read back to the same doubles.
    const Scenario s = LoadScenario(kBase, OverrideTexts(a[i].overrides));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.initial.E_offset(k), a[i].draws[k]) << i;
    EXPECT_EQ(s.environment.current.speed, a[i].draws[3]) << i;
  }
  EXPECT_EQ(differing, 200u * 4u);  // every non-degenerate draw differs with the other seed
  // Draws spread over their bounds (not all on one side).
  double min_x = 1.0, max_x = -1.0;
  for (const SweepRun& r : a) {
    min_x = std::min(min_x, r.draws[0]);
    max_x = std::max(max_x, r.draws[0]);
  }
  EXPECT_LT(min_x, -0.04);
  EXPECT_GT(max_x, 0.04);
  EXPECT_EQ(a[5].draws, SweepDraws(sweep_with(1, 200).monte_carlo, 5));
  // The draws are the documented generator's numbers (sweep.h), produced here directly: a
  // std::mt19937_64 per run seeded with std::seed_seq{seed, index} in 32-bit halves, one
  // uniform_real_distribution per component in file order.
  for (const size_t i : {size_t{0}, size_t{1}, size_t{137}}) {
    std::seed_seq seq{1u, 0u, static_cast<uint32_t>(i), 0u};
    std::mt19937_64 gen(seq);
    std::vector<double> expected;
    for (size_t k = 0; k < 5; ++k) {
      expected.push_back(std::uniform_real_distribution<double>(low[k], high[k])(gen));
    }
    EXPECT_EQ(a[i].draws, expected) << i;
  }
  // And they are uniform: over the 200 runs the mean of each component is (low + high) / 2
  // within 4 standard errors (width / sqrt(12 * 200)).
  for (size_t k = 0; k < 4; ++k) {
    double mean = 0.0;
    for (const SweepRun& r : a) mean += r.draws[k] / static_cast<double>(a.size());
    EXPECT_NEAR(mean, 0.5 * (low[k] + high[k]), 4.0 * (high[k] - low[k]) / std::sqrt(12.0 * 200))
        << k;
  }
}

TEST(SweepFile, ResolvedSweepYamlGivesTheSameRuns) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml",
                ShortSweep("description: d\ngrid:\n  trajectory.speed: [0.2, 0.3]\n  "
                           "controller.tracking_point: [[0.2, 0, 0.2], [0.25, 0, 0.2]]\n" +
                           kMonteCarlo));
  const Sweep sweep = LoadSweep(file);
  const std::string resolved = WriteFile(dir.path() / "r" / "sweep.yaml", ResolvedSweepYaml(sweep));
  const Sweep again = LoadSweep(resolved);
  EXPECT_EQ(fs::absolute(again.base), fs::absolute(sweep.base));
  EXPECT_EQ(again.monte_carlo.seed, 7u);
  const std::vector<SweepRun> r1 = ExpandSweep(sweep), r2 = ExpandSweep(again);
  ASSERT_EQ(r1.size(), r2.size());
  for (size_t i = 0; i < r1.size(); ++i) EXPECT_EQ(r1[i].overrides, r2[i].overrides) << i;
  // A grid of numeric lists has one column per component.
  EXPECT_EQ(sweep.grid[1].columns, (std::vector<std::string>{"controller.tracking_point[0]",
                                                             "controller.tracking_point[1]",
                                                             "controller.tracking_point[2]"}));
}

// ---- bad sweep files: refused before anything runs ------------------------------------------

struct BadSweep {
  const char* what;
  std::string text;      // the sweep file
  const char* expected;  // part of the message (SWEEP: the sweep file's path)
};

class BadSweepFile : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweepFile, ExitTwoNamingTheFileAndTheKeyAndNoOutput) {
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "sweep.yaml", GetParam().text);
  std::string expected = GetParam().expected;
  if (const size_t at = expected.find("SWEEP"); at != std::string::npos)
    expected.replace(at, 5, file);
  // The library's error...
  std::string message = "(no error)";
  try {
    const Sweep sweep = LoadSweep(file);
    ValidateSweep(sweep, ExpandSweep(sweep));
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_THAT(message, HasSubstr(expected)) << GetParam().what;
  // ...is the command's, with exit code 2 and nothing written.
  const std::string out = dir / "out";
  const auto r = RunCli({"sweep", file, "--out", out, "--no-plots", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << GetParam().what << "\n" << r.err;
  EXPECT_THAT(r.err, HasSubstr("handy: error: " + expected)) << GetParam().what;
  EXPECT_FALSE(fs::exists(out)) << GetParam().what;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << GetParam().what << ": something was written beside the sweep file";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSweepFile,
    ::testing::Values(
        BadSweep{"unknown key", ShortSweep("grid: {trajectory.speed: [0.2]}\ncolour: red\n"),
                 "SWEEP: colour: unknown key"},
        BadSweep{
            "unknown key in monte_carlo",
            ShortSweep(
                "monte_carlo: {samples: 2, seeds: 3, uniform: {trajectory.speed: [0.2, 0.3]}}\n"),
            "SWEEP: monte_carlo.seeds: unknown key"},
        BadSweep{"empty grid value list", ShortSweep("grid:\n  trajectory.speed: []\n"),
                 "SWEEP: grid.trajectory.speed: expected a non-empty list of values, got a list of "
                 "0 items"},
        BadSweep{"grid values not a list", ShortSweep("grid:\n  trajectory.speed: 0.2\n"),
                 "SWEEP: grid.trajectory.speed: expected a non-empty list of values, got 0.2"},
        BadSweep{"duplicate grid value", ShortSweep("grid:\n  trajectory.speed: [0.2, 0.2]\n"),
                 "SWEEP: grid.trajectory.speed[1]: duplicate value 0.2"},
        BadSweep{
            "low > high",
            ShortSweep(
                "monte_carlo: {samples: 2, uniform: {environment.current.speed: [0.1, 0.05]}}\n"),
            "SWEEP: monte_carlo.uniform.environment.current.speed: expected low <= high, got low "
            "0.1 > high 0.05"},
        BadSweep{"low > high in a component",
                 ShortSweep("monte_carlo: {samples: 2, uniform: {initial.E_offset: [[0, 0.1, 0], "
                            "[0, 0, 0]]}}\n"),
                 "SWEEP: monte_carlo.uniform.initial.E_offset: expected low <= high (component 1)"},
        BadSweep{"vector bounds of different lengths",
                 ShortSweep("monte_carlo: {samples: 2, uniform: {initial.E_offset: [[0, 0, 0], "
                            "[0.1, 0.1]]}}\n"),
                 "SWEEP: monte_carlo.uniform.initial.E_offset: expected low and high bounds of the "
                 "same length"},
        BadSweep{
            "vector bounds of the wrong length for the key",
            ShortSweep(
                "monte_carlo: {samples: 2, uniform: {initial.E_offset: [[0, 0], [0.1, 0.1]]}}\n"),
            "SWEEP: monte_carlo.uniform.initial.E_offset: expected a list of 3 numbers [m], got a "
            "list of 2 items"},
        BadSweep{
            "a number and a list",
            ShortSweep(
                "monte_carlo: {samples: 2, uniform: {initial.E_offset: [0, [0.1, 0.1, 0.1]]}}\n"),
            "SWEEP: monte_carlo.uniform.initial.E_offset: expected [low, high]"},
        BadSweep{"no grid and no monte_carlo", ShortSweep(""),
                 "SWEEP: grid: expected a grid of values or a monte_carlo section (or both)"},
        BadSweep{"no samples",
                 ShortSweep("monte_carlo: {uniform: {trajectory.speed: [0.2, 0.3]}}\n"),
                 "SWEEP: monte_carlo.samples: missing required key"},
        BadSweep{"zero samples",
                 ShortSweep("monte_carlo: {samples: 0, uniform: {trajectory.speed: [0.2, 0.3]}}\n"),
                 "SWEEP: monte_carlo.samples: expected an integer >= 1, got 0"},
        BadSweep{
            "negative seed",
            ShortSweep(
                "monte_carlo: {samples: 2, seed: -1, uniform: {trajectory.speed: [0.2, 0.3]}}\n"),
            "SWEEP: monte_carlo.seed: expected an integer >= 0"},
        BadSweep{
            "a key on the grid and drawn",
            ShortSweep("grid: {trajectory.speed: [0.2]}\n"
                       "monte_carlo: {samples: 2, uniform: {trajectory.speed: [0.2, 0.3]}}\n"),
            "SWEEP: monte_carlo.uniform.trajectory.speed: also swept by grid.trajectory.speed"},
        BadSweep{
            "too many runs",
            ShortSweep(
                "grid: {trajectory.speed: [0.1, 0.2, 0.3, 0.4]}\n"
                "monte_carlo: {samples: 250001, uniform: {environment.current.speed: [0, 0.1]}}\n"),
            "SWEEP: monte_carlo.samples: the sweep expands to more than 1000000 runs"},
        BadSweep{"missing base", "name: x\nbase: nope.yaml\ngrid: {trajectory.speed: [0.2]}\n",
                 "SWEEP: base: no such scenario file: "},
        BadSweep{"name not a folder name",
                 "name: ../x\nbase: " + kBase + "\ngrid: {trajectory.speed: [0.2]}\n",
                 "SWEEP: name: expected a name usable as a folder name"},
        // Found by loading the scenarios: the grid or Monte Carlo key is named.
        BadSweep{"unknown scenario key on the grid",
                 ShortSweep("grid:\n  controller.foo: [1, 2]\n"),
                 "SWEEP: grid.controller.foo: unknown key (valid keys under controller: "},
        BadSweep{"a grid value out of range",
                 ShortSweep("grid:\n  trajectory.speed: [0.2, -0.1]\n"),
                 "SWEEP: grid.trajectory.speed: expected a number > 0 [m/s], got -0.1 (grid point "
                 "2 of 2"},
        BadSweep{"a design rule broken at a grid point",
                 ShortSweep("grid:\n  controller.tracking_point: [[0.2, 0, 0.2], [0, 0, 0.2]]\n"),
                 "SWEEP: grid.controller.tracking_point: rule 1"},
        BadSweep{"an unknown Monte Carlo key",
                 ShortSweep("monte_carlo: {samples: 2, uniform: {initial.offset: [0, 1]}}\n"),
                 "SWEEP: monte_carlo.uniform.initial.offset: unknown key"},
        BadSweep{
            "a Monte Carlo bound out of range",
            ShortSweep(
                "monte_carlo: {samples: 2, uniform: {environment.current.speed: [-0.1, 0.1]}}\n"),
            "SWEEP: monte_carlo.uniform.environment.current.speed: expected a number >= 0 [m/s], "
            "got -0.1 (every Monte Carlo key at its low bound"},
        BadSweep{"a bad value in set",
                 "name: x\nbase: " + kBase +
                     "\nset: {controller.Kp: -8}\ngrid: {trajectory.speed: [0.2]}\n",
                 "SWEEP: set.controller.Kp: expected a number > 0"}));

TEST(SweepCommand, CommandLineOverrideErrorsNameTheOverride) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml", ShortSweep("grid: {trajectory.speed: [0.2, 0.3]}\n"));
  const auto r = RunCli({"sweep", file, "--out", dir / "out", "--set", "simulation.dt=-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("handy: error: --set simulation.dt: expected a number > 0"));
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SweepCommand, JobsMustBePositive) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml", ShortSweep("grid: {trajectory.speed: [0.2]}\n"));
  const auto r = RunCli({"sweep", file, "--out", dir / "out", "--jobs", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--jobs: expected an integer >= 1, got 0"));
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SweepCommand, ANonEmptyOutputFolderIsRefusedWithoutForce) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml", ShortSweep("grid: {trajectory.speed: [0.2, 0.3]}\n"));
  const fs::path out = dir.path() / "out";
  WriteFile(out / "keep.txt", "mine");
  const auto refused = RunCli({"sweep", file, "--out", out.string(), "--no-plots"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("handy: error: " + out.string() +
                                     ": the output folder is not empty; use --force"));
  EXPECT_EQ(ReadFile(out / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
  // --force replaces only a folder handy wrote: not this one...
  const auto not_handys =
      RunCli({"sweep", file, "--out", out.string(), "--no-plots", "--force", "--quiet"});
  EXPECT_EQ(not_handys.exit_code, 2);
  EXPECT_THAT(not_handys.err, HasSubstr(out.string() + ": --force replaces only a folder handy"));
  EXPECT_EQ(ReadFile(out / "keep.txt"), "mine");
  // ...but once it holds handy's marker, it is replaced, and nothing temporary is left beside it.
  WriteFile(out / kOutputMarker, "");
  const auto forced =
      RunCli({"sweep", file, "--out", out.string(), "--no-plots", "--force", "--quiet"});
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "runs.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

// ---- running ----------------------------------------------------------------------------------

/// Pitch started at 85 deg and pitching up at 1 rad/s (RSM has no pitch actuation): the run
/// crosses the simulator's 89 deg limit at t = 0.11 s, a numerical failure inside the sweep.
const std::string kFailingGrid =
    "grid:\n"
    "  initial.attitude_deg: [[0, 0, 0], [0, 85, 0]]\n"
    "  initial.nu: [auto, [0, 0, 0, 0, 1, 0]]\n";

TEST(RunSweep, ANumericallyFailingVariantIsAFailedRowAndTheOthersFinish) {
  TempDir dir;
  const std::string file = WriteFile(dir.path() / "s.yaml", ShortSweep(kFailingGrid));
  const Sweep sweep = LoadSweep(file);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  ValidateSweep(sweep, runs);
  const SweepResult r = RunSweep(sweep, runs, dir.path() / "out", {});
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_TRUE(r.runs[0].finished());
  EXPECT_TRUE(r.runs[1].finished());
  EXPECT_TRUE(r.runs[2].finished());
  EXPECT_FALSE(r.runs[3].finished());
  EXPECT_TRUE(r.runs[3].simulated);
  EXPECT_THAT(r.runs[3].message, HasSubstr("t = "));
  EXPECT_THAT(r.runs[3].message, HasSubstr("pitch"));
  EXPECT_EQ(r.Finished(), 3u);

  const Table t(ReadFile(dir.path() / "out" / "runs.csv"));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.At(3, "status"), "failed");
  EXPECT_EQ(t.At(3, "message"), r.runs[3].message);
  EXPECT_EQ(t.At(3, "initial.attitude_deg[1]"), "85");
  EXPECT_EQ(t.At(3, "initial.nu"), "[0, 0, 0, 0, 1, 0]");  // not all lists: one column
  EXPECT_LT(t.Num(3, "sim_time_s"), 2.0);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(t.At(i, "status"), "finished");
    EXPECT_EQ(t.At(i, "message"), "");
    EXPECT_DOUBLE_EQ(t.Num(i, "sim_time_s"), 2.0);
  }
  const nlohmann::json j = ReadJson(dir.path() / "out" / "summary.json");
  EXPECT_EQ(j["finished"], 3);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["failures"][0]["index"], 3);
  EXPECT_EQ(j["failures"][0]["message"], r.runs[3].message);
  EXPECT_EQ(j["groups"][3]["finished"], 0);
  EXPECT_TRUE(j["groups"][3]["stats"]["max_abs_e_x_mm"]["mean"].is_null());
  EXPECT_TRUE(j["groups"][3]["worst"].is_null());
  EXPECT_THAT(
      ReadFile(dir.path() / "out" / "summary.md"),
      HasSubstr("- run 3 (initial.attitude_deg=[0, 85, 0], initial.nu=[0, 0, 0, 0, 1, 0]): " +
                r.runs[3].message));
}

// A sweep's run keeps no log: it accumulates the metrics as the steps come (RunSweepRun), where
// `handy run` computes them from the whole log (RunScenario, ComputeMetrics). Both must give
// every metric bit for bit, on a finished run with metrics_from, a failed run (its failing step
// counted, applied) and runs whose thrusters' forces differ from their commands (a lag, a fault).
TEST(RunSweepRun, ItsMetricsAreRunScenariosBitForBit) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml",
                "name: short\nbase: " + kBase +
                    "\nset:\n  simulation.duration: 3\n  simulation.metrics_from: 0.5\n"
                    "  environment.current.speed: 0.05\n" +
                    kFailingGrid +
                    "  vehicle.thrusters[0].time_constant: [0, 0.2]\n"
                    "  faults: [[], [{thruster: T3, at: 1.005, force: 0}]]\n");
  const Sweep sweep = LoadSweep(file);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  ASSERT_EQ(runs.size(), 16u);
  size_t failed = 0;
  for (const SweepRun& run : runs) {
    const SweepRunOutcome o = RunSweepRun(sweep, run, {});
    ASSERT_TRUE(o.simulated) << run.index << ": " << o.message;
    Scenario scenario = LoadScenario(sweep.base, OverrideTexts(run.overrides));
    scenario.batch_run = run.index;
    const RunResult r = RunScenario(scenario);
    EXPECT_EQ(o.status, r.status) << run.index;
    EXPECT_EQ(o.message, r.message) << run.index;
    EXPECT_EQ(o.solution, r.solution) << run.index;
    EXPECT_EQ(o.metrics.steps, r.metrics.steps) << run.index;
    EXPECT_EQ(o.metrics.sim_time_s, r.metrics.sim_time_s) << run.index;
    EXPECT_EQ(o.metrics.from_s, r.metrics.from_s) << run.index;
    for (const MetricField& f : kMetricFields) {
      EXPECT_EQ(f.Value(o.metrics), f.Value(r.metrics)) << run.index << " " << f.key;
    }
    failed += r.finished() ? 0 : 1;
  }
  EXPECT_EQ(failed, 4u);  // the pitch-up start, with each thruster and fault variant
}

/// Every column but the wall-clock ones.
std::vector<std::vector<std::string>> WithoutWallTime(const Table& t) {
  std::vector<std::vector<std::string>> rows;
  const size_t wall = t.Col("wall_time_s"), sps = t.Col("steps_per_second");
  for (auto row : t.rows) {
    row[wall] = row[sps] = "";
    rows.push_back(row);
  }
  return rows;
}

TEST(RunSweep, JobsDoNotChangeTheTableAndEachRowReproducesItsRun) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml",
                ShortSweep("grid:\n  trajectory.speed: [0.2, 0.3]\n" + kMonteCarlo, 3.0));
  const Sweep sweep = LoadSweep(file);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  ValidateSweep(sweep, runs);
  SweepOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  const SweepResult r1 = RunSweep(sweep, runs, dir.path() / "one", one);
  const SweepResult r2 = RunSweep(sweep, runs, dir.path() / "two", two);
  EXPECT_EQ(r1.jobs, 1);
  EXPECT_EQ(r2.jobs, 2);
  const Table t1(ReadFile(dir.path() / "one" / "runs.csv"));
  const Table t2(ReadFile(dir.path() / "two" / "runs.csv"));
  ASSERT_EQ(t1.rows.size(), 6u);
  EXPECT_EQ(t1.header, t2.header);
  EXPECT_EQ(WithoutWallTime(t1), WithoutWallTime(t2));
  EXPECT_EQ(t1.header, (std::vector<std::string>{"index",
                                                 "trajectory.speed",
                                                 "initial.E_offset[0]",
                                                 "initial.E_offset[1]",
                                                 "initial.E_offset[2]",
                                                 "environment.current.speed",
                                                 "status",
                                                 "message",
                                                 "steps",
                                                 "sim_time_s",
                                                 "wall_time_s",
                                                 "steps_per_second",
                                                 "max_abs_e_x_m",
                                                 "max_abs_e_y_m",
                                                 "max_abs_e_z_m",
                                                 "rms_e_x_m",
                                                 "rms_e_y_m",
                                                 "rms_e_z_m",
                                                 "max_abs_e_psi_deg",
                                                 "max_abs_phi_deg",
                                                 "max_abs_theta_deg",
                                                 "max_thruster_force_N",
                                                 "thrust_effort_N2s",
                                                 "final_e_x_m",
                                                 "final_e_y_m",
                                                 "final_e_z_m",
                                                 "final_e_psi_deg",
                                                 "overrides"}));

  // Every row: its draw columns are the run's draws; its overrides, after the base, give
  // the same metrics bit for bit (the columns are the shortest round-trip texts).
  for (size_t i = 0; i < t1.rows.size(); ++i) {
    EXPECT_EQ(t1.At(i, "index"), std::to_string(i));
    EXPECT_EQ(t1.At(i, "status"), "finished");
    EXPECT_EQ(t1.Num(i, "initial.E_offset[1]"), runs[i].draws[1]);
    EXPECT_EQ(t1.Num(i, "environment.current.speed"), runs[i].draws[3]);
    const std::vector<std::string> overrides = Split(t1.At(i, "overrides"), ';');
    EXPECT_EQ(overrides, runs[i].ReproducingOverrides());
    const RunResult again = RunScenario(LoadScenario(kBase, overrides));
    ASSERT_TRUE(again.finished());
    const Metrics& m = again.metrics;
    EXPECT_EQ(t1.Num(i, "steps"), static_cast<double>(m.steps));
    EXPECT_EQ(t1.Num(i, "max_abs_e_x_m"), m.max_abs_e_x_m) << i;
    EXPECT_EQ(t1.Num(i, "max_abs_e_y_m"), m.max_abs_e_y_m) << i;
    EXPECT_EQ(t1.Num(i, "max_abs_e_z_m"), m.max_abs_e_z_m) << i;
    EXPECT_EQ(t1.Num(i, "rms_e_y_m"), m.rms_e_y_m) << i;
    EXPECT_EQ(t1.Num(i, "max_abs_e_psi_deg"), m.max_abs_e_psi_deg) << i;
    EXPECT_EQ(t1.Num(i, "max_abs_phi_deg"), m.max_abs_phi_deg) << i;
    EXPECT_EQ(t1.Num(i, "max_thruster_force_N"), m.max_thruster_force_N) << i;
    EXPECT_EQ(t1.Num(i, "thrust_effort_N2s"), m.thrust_effort_N2s) << i;
    EXPECT_EQ(t1.Num(i, "final_e_y_m"), m.final_e_y_m) << i;
    EXPECT_EQ(r1.runs[i].metrics.max_abs_e_y_m, m.max_abs_e_y_m) << i;
  }
  // The draws make a difference: the runs of one grid point differ.
  EXPECT_NE(t1.At(0, "max_abs_e_x_m"), t1.At(1, "max_abs_e_x_m"));
}

// Sensor noise in a sweep: run i draws from RunSeed(sensors.seed, i), so two runs that differ
// only in what the metrics count end apart (different noise), and the sweep run again gives the
// same table; without noise the two runs end at the same state.
TEST(RunSweep, ItsRunsGetDifferentReproducibleNoise) {
  const auto final_errors = [](const std::string& noise) {
    TempDir dir;
    const std::string file =
        WriteFile(dir.path() / "s.yaml",
                  fmt::format("name: short\nbase: {}\nset: {{simulation.duration: 2{}}}\n"
                              "grid:\n  simulation.metrics_from: [0, 0.5]\n",
                              kBase, noise));
    const Sweep sweep = LoadSweep(file);
    const std::vector<SweepRun> runs = ExpandSweep(sweep);
    ValidateSweep(sweep, runs);
    const SweepResult r = RunSweep(sweep, runs, dir.path() / "out", {});
    std::vector<double> e;
    for (const SweepRunOutcome& o : r.runs) {
      EXPECT_TRUE(o.finished()) << o.message;
      e.push_back(o.metrics.final_e_x_m);
    }
    return e;
  };
  const std::vector<double> quiet = final_errors("");
  ASSERT_EQ(quiet.size(), 2u);
  EXPECT_EQ(quiet[0], quiet[1]);
  const std::string noise = ", sensors.noise.eta: 0.01, sensors.seed: 3";
  const std::vector<double> a = final_errors(noise), b = final_errors(noise);
  EXPECT_NE(a[0], a[1]);
  EXPECT_EQ(a, b);
}

TEST(RunSweep, SummaryStatisticsAreThoseOfRunsCsv) {
  TempDir dir;
  const std::string file =
      WriteFile(dir.path() / "s.yaml",
                ShortSweep("grid:\n  controller.solution: [roll, yaw]\n"
                           "monte_carlo:\n  samples: 4\n  uniform:\n"
                           "    initial.E_offset: [[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]\n"));
  const Sweep sweep = LoadSweep(file);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  RunSweep(sweep, runs, dir.path() / "out", {});
  const Table t(ReadFile(dir.path() / "out" / "runs.csv"));
  const nlohmann::json j = ReadJson(dir.path() / "out" / "summary.json");
  EXPECT_EQ(j["runs"], 8);
  EXPECT_EQ(j["finished"], 8);
  EXPECT_EQ(j["grid_keys"], nlohmann::json::array({"controller.solution"}));
  ASSERT_EQ(j["groups"].size(), 2u);
  const std::map<std::string, std::function<double(size_t)>> quantity = {
      {"max_abs_e_x_mm", [&](size_t i) { return 1e3 * t.Num(i, "max_abs_e_x_m"); }},
      {"max_abs_e_y_mm", [&](size_t i) { return 1e3 * t.Num(i, "max_abs_e_y_m"); }},
      {"max_abs_e_z_mm", [&](size_t i) { return 1e3 * t.Num(i, "max_abs_e_z_m"); }},
      {"max_abs_e_xyz_mm",
       [&](size_t i) {
         return 1e3 * std::max({t.Num(i, "max_abs_e_x_m"), t.Num(i, "max_abs_e_y_m"),
                                t.Num(i, "max_abs_e_z_m")});
       }},
      {"max_abs_e_psi_deg", [&](size_t i) { return t.Num(i, "max_abs_e_psi_deg"); }},
      {"max_abs_phi_deg", [&](size_t i) { return t.Num(i, "max_abs_phi_deg"); }},
      {"max_abs_theta_deg", [&](size_t i) { return t.Num(i, "max_abs_theta_deg"); }},
      {"max_thruster_force_N", [&](size_t i) { return t.Num(i, "max_thruster_force_N"); }},
      {"thrust_effort_N2s", [&](size_t i) { return t.Num(i, "thrust_effort_N2s"); }},
  };
  for (size_t g = 0; g < 2; ++g) {
    const nlohmann::json& group = j["groups"][g];
    EXPECT_EQ(group["label"], g == 0 ? "controller.solution=roll" : "controller.solution=yaw");
    EXPECT_EQ(group["runs"], 4);
    EXPECT_EQ(group["finished"], 4);
    ASSERT_EQ(group["stats"].size(), quantity.size());
    for (const auto& [key, value] : quantity) {
      std::vector<double> x;
      for (size_t i = 4 * g; i < 4 * g + 4; ++i) x.push_back(value(i));
      double mean = 0.0;
      for (double v : x) mean += v;
      mean /= 4.0;
      double ss = 0.0;
      for (double v : x) ss += (v - mean) * (v - mean);
      const nlohmann::json& s = group["stats"][key];
      EXPECT_DOUBLE_EQ(s["mean"].get<double>(), mean) << g << " " << key;
      EXPECT_DOUBLE_EQ(s["std"].get<double>(), std::sqrt(ss / 3.0)) << g << " " << key;
      EXPECT_DOUBLE_EQ(s["min"].get<double>(), *std::min_element(x.begin(), x.end())) << key;
      EXPECT_DOUBLE_EQ(s["max"].get<double>(), *std::max_element(x.begin(), x.end())) << key;
    }
    // The worst run is the one with the largest peak position error, with its command.
    size_t worst = 4 * g;
    for (size_t i = 4 * g; i < 4 * g + 4; ++i)
      if (quantity.at("max_abs_e_xyz_mm")(i) > quantity.at("max_abs_e_xyz_mm")(worst)) worst = i;
    EXPECT_EQ(group["worst"]["index"], worst);
    EXPECT_THAT(group["worst"]["command"].get<std::string>(),
                HasSubstr("handy run " + kBase +
                          " --set simulation.duration=2 --set "
                          "controller.solution=" +
                          std::string(g == 0 ? "roll" : "yaw") + " --set 'initial.E_offset=["));
    EXPECT_EQ(group["worst"]["overrides"], runs[worst].ReproducingOverrides());
  }
  const std::string md = ReadFile(dir.path() / "out" / "summary.md");
  EXPECT_THAT(md, HasSubstr("## controller.solution=yaw"));
  EXPECT_THAT(
      md, HasSubstr(fmt::format("| peak e_y [mm] | {:.2f} |",
                                j["groups"][1]["stats"]["max_abs_e_y_mm"]["mean"].get<double>())));
  EXPECT_THAT(md, HasSubstr("## Worst run of the sweep"));
  // sweep.yaml is the resolved sweep file.
  EXPECT_EQ(ExpandSweep(LoadSweep((dir.path() / "out" / "sweep.yaml").string()))[5].overrides,
            runs[5].overrides);
}

// ---- the command ------------------------------------------------------------------------------

TEST(SweepCommand, RunsWritesTheTablesAndPrintsTheSummary) {
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml", ShortSweep("grid:\n  trajectory.speed: [0.2, 0.3]\n" + kMonteCarlo));
  const std::string out = dir / "out";
  const auto r = RunCli({"sweep", file, "--out", out, "--no-plots", "--jobs", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("error")));  // progress only, and none within a second
  EXPECT_THAT(r.out, HasSubstr("sweep short: 6 runs, 6 finished, 0 failed in "));
  EXPECT_THAT(r.out, HasSubstr("runs/s)"));
  EXPECT_THAT(r.out, HasSubstr("worst run "));
  EXPECT_THAT(r.out, HasSubstr("table: " + out + "/runs.csv"));
  for (const char* f : {"runs.csv", "summary.md", "summary.json", "sweep.yaml"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  EXPECT_FALSE(fs::exists(fs::path(out) / "figures"));
  const auto quiet = RunCli({"sweep", file, "--out", out, "--no-plots", "--force", "--quiet"});
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
  EXPECT_THAT(quiet.out, Not(HasSubstr("worst run")));
}

TEST(SweepCommand, DrawsTheFigure) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0) {
    HANDY_SKIP_OR_FAIL_IN_CI("no matplotlib for /usr/bin/python3");
  }
  TempDir dir;
  const std::string file = WriteFile(
      dir.path() / "s.yaml",
      ShortSweep("grid:\n  trajectory.speed: [0.2, 0.3]\nmonte_carlo:\n  samples: 2\n  uniform:\n"
                 "    environment.current.speed: [0, 0.05]\n"));
  const std::string out = dir / "out";
  const auto r = RunCli({"sweep", file, "--out", out, "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("figure: " + out + "/figures/sweep.png"));
  EXPECT_GT(fs::file_size(fs::path(out) / "figures" / "sweep.png"), 1000u);
  EXPECT_GT(fs::file_size(fs::path(out) / "figures" / "sweep.pdf"), 1000u);
}

// ---- error levels (monte_carlo.levels, centre, common_draws) and success -------------------

const std::string kPlantBase = std::string(HANDY_SOURCE_DIR) + "/scenarios/paper-robustness.yaml";

/// A sweep of the robustness base with the model-error keys of studies/sweep-robustness-model.yaml
/// at levels 0, 0.1 and 0.5, over H_p and H_r.
std::string LevelSweep(const std::string& extra = "", bool common = true) {
  return fmt::format(
      "name: levels\nbase: {}\nset: {{simulation.duration: 2}}\n{}"
      "grid:\n  controller.solution: [roll, yaw]\n"
      "monte_carlo:\n  samples: 3\n  seed: 5\n  common_draws: {}\n  levels: [0, 0.1, 0.5]\n"
      "  uniform:\n"
      "    plant.perturb.mass: [-1, 1]\n"
      "    plant.perturb.added_mass: [[-1, -1, -1, -1, -1, -1], [1, 1, 1, 1, 1, 1]]\n"
      "    plant.perturb.cg_offset: [[-0.01, -0.01, -0.01], [0.01, 0.01, 0.01]]\n"
      "  centre:\n"
      "    plant.perturb.mass: 1\n"
      "    plant.perturb.added_mass: [1, 1, 1, 1, 1, 1]\n",
      kPlantBase, extra, common ? "true" : "false");
}

TEST(SweepLevels, EachValueIsItsCentrePlusTheLevelTimesItsOwnDraw) {
  TempDir dir;
  const Sweep sweep = LoadSweep(WriteFile(dir.path() / "s.yaml", LevelSweep()));
  // The levels are one more grid axis, the last, which sets no scenario key.
  ASSERT_EQ(sweep.grid.size(), 2u);
  EXPECT_EQ(sweep.grid[1].key, "level");
  EXPECT_TRUE(sweep.grid[1].is_level);
  EXPECT_EQ(sweep.grid[1].values, (std::vector<std::string>{"0", "0.1", "0.5"}));
  EXPECT_EQ(sweep.GridPoints(), 6u);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  ASSERT_EQ(runs.size(), 18u);
  const double levels[] = {0.0, 0.1, 0.5};
  const double centre[10] = {1, 1, 1, 1, 1, 1, 1, 0, 0, 0};  // mass, added mass, CG offset
  for (const SweepRun& run : runs) {
    const size_t level = run.point % 3;
    EXPECT_EQ(run.grid_choice, (std::vector<size_t>{run.point / 3, level})) << run.index;
    EXPECT_EQ(run.level, levels[level]);
    // common_draws: sample s draws the same x at every grid point and level.
    const std::vector<double> x = SweepDraws(sweep.monte_carlo, run.sample);
    ASSERT_EQ(run.draws.size(), 10u);
    for (size_t k = 0; k < 10; ++k) {
      EXPECT_EQ(run.draws[k], centre[k] + levels[level] * x[k]) << run.index << " " << k;
      const double half = k < 7 ? levels[level] : 0.01 * levels[level];  // [1 - l, 1 + l]
      EXPECT_LE(std::abs(run.draws[k] - centre[k]), half) << run.index << " " << k;
    }
    if (level == 0) {
      EXPECT_EQ(run.draws, std::vector<double>(centre, centre + 10));
    }
    for (const RunOverride& o : run.overrides) EXPECT_NE(o.text.rfind("level", 0), 0u) << o.text;
    EXPECT_EQ(run.overrides.back().origin, "monte_carlo.uniform.plant.perturb.cg_offset");
  }
  // The same sample at another level is the same direction scaled, and H_p and H_r meet the
  // same plants.
  EXPECT_EQ(runs[0 * 3 + 2 * 3 + 1].draws, runs[1 * 9 + 2 * 3 + 1].draws);
  EXPECT_NE(runs[2 * 3 + 1].draws, runs[2 * 3 + 2].draws);
  // Without common_draws, run i draws from its index, as any sweep.
  const Sweep own = LoadSweep(WriteFile(dir.path() / "own.yaml", LevelSweep("", false)));
  const std::vector<SweepRun> own_runs = ExpandSweep(own);
  const std::vector<double> x13 = SweepDraws(own.monte_carlo, 13);
  EXPECT_EQ(own_runs[13].draws[0], 1.0 + own_runs[13].level * x13[0]);
  EXPECT_NE(own_runs[13].draws, runs[13].draws);
  // A run's overrides read back to the drawn doubles, bit for bit.
  const Scenario s = LoadScenario(sweep.base, OverrideTexts(runs[17].overrides));
  EXPECT_EQ(s.plant.perturb.mass, runs[17].draws[0]);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(s.plant.perturb.added_mass(k), runs[17].draws[1 + k]);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.plant.perturb.r_G_offset(k), runs[17].draws[7 + k]);
  EXPECT_NO_THROW(ValidateSweep(sweep, runs));
  // The resolved sweep gives the same runs.
  const Sweep again =
      LoadSweep(WriteFile(dir.path() / "r" / "sweep.yaml", ResolvedSweepYaml(sweep)));
  const std::vector<SweepRun> runs2 = ExpandSweep(again);
  ASSERT_EQ(runs2.size(), runs.size());
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs2[i].overrides, runs[i].overrides) << i;
  EXPECT_TRUE(again.monte_carlo.common_draws);
  EXPECT_EQ(again.monte_carlo.levels, sweep.monte_carlo.levels);
  ASSERT_EQ(again.monte_carlo.centre.size(), 2u);
  EXPECT_EQ(again.monte_carlo.centre[1].values, std::vector<double>(6, 1.0));
  EXPECT_EQ(again.success_max_error, INFINITY);  // not given: written as absent
  const Sweep with_success =
      LoadSweep(WriteFile(dir.path() / "w.yaml", LevelSweep("success_max_error: 0.03\n")));
  EXPECT_EQ(LoadSweep(WriteFile(dir.path() / "w" / "sweep.yaml", ResolvedSweepYaml(with_success)))
                .success_max_error,
            0.03);
}

TEST(SweepLevels, ErrorsChangeThePlantOnlyTheControllersModelStaysTheScenarios) {
  TempDir dir;
  const Sweep sweep = LoadSweep(WriteFile(dir.path() / "s.yaml", LevelSweep()));
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  const BuiltScenario nominal = BuildScenario(LoadScenario(kBase));
  const VehicleParams& rsm = nominal.model->params();
  for (const size_t i : {size_t{4}, size_t{17}}) {  // H_p at level 0.1, H_r at level 0.5
    const BuiltScenario b =
        BuildScenario(LoadScenario(sweep.base, OverrideTexts(runs[i].overrides)));
    // The controller's model is the scenario's vehicle, untouched.
    const VehicleParams& model = b.model->params();
    EXPECT_EQ(model.mass, rsm.mass) << i;
    EXPECT_EQ(model.added_mass, rsm.added_mass) << i;
    EXPECT_EQ(model.r_G, rsm.r_G) << i;
    EXPECT_EQ(b.model->M(), nominal.model->M()) << i;
    // The plant is perturbed by the run's draws.
    ASSERT_TRUE(b.sim.plant) << i;
    const VehicleParams& plant = b.sim.plant->params();
    EXPECT_DOUBLE_EQ(plant.mass, rsm.mass * runs[i].draws[0]) << i;
    for (int k = 0; k < 6; ++k)
      EXPECT_DOUBLE_EQ(plant.added_mass(k), rsm.added_mass(k) * runs[i].draws[1 + k]) << i;
    for (int k = 0; k < 3; ++k)
      EXPECT_DOUBLE_EQ(plant.r_G(k), rsm.r_G(k) + runs[i].draws[7 + k]) << i;
    EXPECT_NE(plant.mass, rsm.mass) << i;
  }
}

TEST(SweepLevels, LevelZeroIsTheNominalRunAndSuccessAndPercentilesAreThoseOfRunsCsv) {
  TempDir dir;
  // Success within 2 mm over 2 s: some runs of level 0.5 miss it (whichever they are, the
  // counts must be those of runs.csv).
  const std::string file =
      WriteFile(dir.path() / "s.yaml", LevelSweep("success_max_error: 0.002\n"));
  const Sweep sweep = LoadSweep(file);
  EXPECT_EQ(sweep.success_max_error, 0.002);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);
  const SweepResult result = RunSweep(sweep, runs, dir.path() / "out", {});
  // Level 0 is the base scenario bit for bit (a factor 1 and an offset 0 change nothing).
  for (const char* solution : {"roll", "yaw"}) {
    const RunResult nominal = RunScenario(LoadScenario(
        kPlantBase, {"simulation.duration=2", std::string("controller.solution=") + solution}));
    const size_t first = std::string(solution) == "roll" ? 0 : 9;
    for (size_t i = first; i < first + 3; ++i) {
      EXPECT_EQ(result.runs[i].metrics.max_abs_e_y_m, nominal.metrics.max_abs_e_y_m) << i;
      EXPECT_EQ(result.runs[i].metrics.thrust_effort_N2s, nominal.metrics.thrust_effort_N2s) << i;
    }
  }
  const Table t(ReadFile(dir.path() / "out" / "runs.csv"));
  const nlohmann::json j = ReadJson(dir.path() / "out" / "summary.json");
  EXPECT_EQ(j["success_max_error_m"], 0.002);
  EXPECT_EQ(j["grid_keys"], nlohmann::json::array({"controller.solution", "level"}));
  ASSERT_EQ(j["groups"].size(), 6u);
  size_t missed = 0;
  for (size_t g = 0; g < 6; ++g) {
    const nlohmann::json& group = j["groups"][g];
    EXPECT_EQ(group["values"]["level"], sweep.grid[1].values[g % 3]);
    size_t succeeded = 0;
    std::vector<double> peak, yaw;
    for (size_t i = 3 * g; i < 3 * g + 3; ++i) {
      EXPECT_EQ(t.Num(i, "level"), runs[i].level);
      const bool finished = t.At(i, "status") == "finished";
      const double e = 1e3 * std::max({t.Num(i, "max_abs_e_x_m"), t.Num(i, "max_abs_e_y_m"),
                                       t.Num(i, "max_abs_e_z_m")});
      succeeded += finished && e <= 2.0;
      peak.push_back(finished ? e : INFINITY);
      yaw.push_back(finished ? t.Num(i, "max_abs_e_psi_deg") : INFINITY);
    }
    missed += 3 - succeeded;
    EXPECT_EQ(group["succeeded"], succeeded) << g;
    EXPECT_DOUBLE_EQ(group["success_rate"].get<double>(), succeeded / 3.0) << g;
    // Nearest rank of 3 runs: 5th -> the 1st, median -> the 2nd, 95th -> the 3rd.
    for (auto [key, x] :
         {std::pair{"max_abs_e_xyz_mm", peak}, std::pair{"max_abs_e_psi_deg", yaw}}) {
      std::sort(x.begin(), x.end());
      const nlohmann::json& s = group["stats"][key];
      const auto number = [](const nlohmann::json& v) {
        return v.is_string() ? (v == "inf" ? INFINITY : NAN) : v.get<double>();
      };
      EXPECT_EQ(number(s["p05"]), x[0]) << g << key;
      EXPECT_EQ(number(s["p50"]), x[1]) << g << key;
      EXPECT_EQ(number(s["p95"]), x[2]) << g << key;
    }
  }
  EXPECT_GT(missed, 0u) << "the threshold never bit: the success test checks nothing";
  EXPECT_LT(missed, 18u) << "no run succeeded: the success test checks nothing";
}

INSTANTIATE_TEST_SUITE_P(
    Levels, BadSweepFile,
    ::testing::Values(
        BadSweep{"a negative level",
                 ShortSweep("monte_carlo: {samples: 2, levels: [0, -0.1], uniform: "
                            "{environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.levels[1]: expected a finite number >= 0 (an error level), "
                 "got -0.1"},
        BadSweep{"a level that is not a number",
                 ShortSweep("monte_carlo: {samples: 2, levels: [low], uniform: "
                            "{environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.levels[0]: expected a finite number >= 0"},
        BadSweep{"no levels",
                 ShortSweep("monte_carlo: {samples: 2, levels: [], uniform: "
                            "{environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.levels: expected a non-empty list of numbers >= 0"},
        BadSweep{"a duplicate level",
                 ShortSweep("monte_carlo: {samples: 2, levels: [0.1, 0.1], uniform: "
                            "{environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.levels[1]: duplicate level 0.1"},
        BadSweep{"a centre without levels",
                 ShortSweep("monte_carlo: {samples: 2, centre: {environment.current.speed: 0}, "
                            "uniform: {environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.centre: only with monte_carlo.levels"},
        BadSweep{"a centre of a key not drawn",
                 ShortSweep("monte_carlo: {samples: 2, levels: [1], centre: {trajectory.speed: 0}, "
                            "uniform: {environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.centre.trajectory.speed: expected a key of "
                 "monte_carlo.uniform"},
        BadSweep{
            "a centre of the wrong length",
            ShortSweep("monte_carlo: {samples: 2, levels: [1], centre: {initial.E_offset: "
                       "[0, 0]}, uniform: {initial.E_offset: [[0, 0, 0], [0.1, 0.1, 0.1]]}}\n"),
            "SWEEP: monte_carlo.centre.initial.E_offset: expected a list of 3 finite numbers"},
        BadSweep{"a grid key named level beside levels",
                 ShortSweep("grid: {level: [1]}\nmonte_carlo: {samples: 2, levels: [1], uniform: "
                            "{environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.levels: the grid has a key 'level'"},
        BadSweep{"the largest level takes a value out of range",
                 ShortSweep("monte_carlo: {samples: 2, levels: [0, 2], centre: "
                            "{environment.current.speed: 0.1}, uniform: "
                            "{environment.current.speed: [-0.1, 0.1]}}\n"),
                 "SWEEP: monte_carlo.uniform.environment.current.speed: expected a number >= 0 "
                 "[m/s], got -0.1 (every Monte Carlo key at its low bound"},
        BadSweep{"common_draws not a bool",
                 ShortSweep("monte_carlo: {samples: 2, common_draws: sometimes, uniform: "
                            "{environment.current.speed: [0, 0.1]}}\n"),
                 "SWEEP: monte_carlo.common_draws: expected"},
        BadSweep{"success_max_error not > 0",
                 ShortSweep("success_max_error: 0\ngrid: {trajectory.speed: [0.2]}\n"),
                 "SWEEP: success_max_error: expected a number > 0 [m]"}));

}  // namespace
}  // namespace handy::io
