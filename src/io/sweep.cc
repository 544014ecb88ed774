#include "handy/io/sweep.h"

#include <fmt/format.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <system_error>

#include "handy/common/error.h"
#include "handy/io/builder.h"
#include "handy/io/interrupt.h"
#include "handy/io/sweep_report.h"
#include "handy/io/tracking_point_design.h"
#include "handy/io/yaml_reader.h"
#include "handy/sim/metrics.h"

#include "batch_common.h"
#include "sweep_folder.h"

namespace handy::io {
namespace {

using detail::CheckKeyLength;
using detail::FlowText;
using detail::KeyUnder;
using detail::Normalized;
using detail::OverrideKey;
using detail::SetOverrides;

namespace fs = std::filesystem;

/// A grid or Monte Carlo key must be a dotted key that --set accepts.
void CheckDottedKey(const YamlReader& r, const std::string& key) {
  CheckKeyLength(r, "", key);
  try {
    ParseOverride(key + "=0");
  } catch (const InputError&) {
    throw r.Error(key,
                  "expected a dotted scenario key such as trajectory.speed or "
                  "initial.E_offset");
  }
  if (key.find(';') != std::string::npos) throw r.Error(key, "a key cannot hold ';'");
}

/// The number of a node (finite), or an error at `key` (of reader r) naming `what`.
double FiniteNumber(const YamlReader& r, const std::string& key, const YAML::Node& n,
                    const std::string& what) {
  double x = 0.0;
  if (!ScalarNumber(n, &x) || !std::isfinite(x)) throw r.Expected(key, what, n);
  return x;
}

/// `KEY: [low, high]` of monte_carlo.uniform.
SweepUniform ParseUniform(const YamlReader& u, const std::string& key, const YAML::Node& n) {
  const std::string form =
      "[low, high]: two numbers, or two lists of numbers of the same length for a vector key";
  if (!n.IsSequence() || n.size() != 2) throw u.Expected(key, form, n);
  SweepUniform p;
  p.key = key;
  const YAML::Node lo = n[0], hi = n[1];
  if (lo.IsScalar() && hi.IsScalar()) {
    p.low.push_back(FiniteNumber(u, key, lo, "a finite number as low bound (" + form + ")"));
    p.high.push_back(FiniteNumber(u, key, hi, "a finite number as high bound (" + form + ")"));
  } else if (lo.IsSequence() && hi.IsSequence()) {
    if (lo.size() == 0 || lo.size() != hi.size()) {
      throw u.Error(key, fmt::format("expected low and high bounds of the same length (one "
                                     "number per component), got {} and {} numbers",
                                     lo.size(), hi.size()));
    }
    p.is_list = true;
    for (size_t j = 0; j < lo.size(); ++j) {
      p.low.push_back(FiniteNumber(u, fmt::format("{}[0][{}]", key, j), lo[j], "a finite number"));
      p.high.push_back(FiniteNumber(u, fmt::format("{}[1][{}]", key, j), hi[j], "a finite number"));
    }
  } else {
    throw u.Expected(key, form + " (not a number and a list)", n);
  }
  for (size_t j = 0; j < p.low.size(); ++j) {
    if (p.low[j] > p.high[j]) {
      const std::string which = p.is_list ? fmt::format(" (component {})", j) : "";
      throw u.Error(key, fmt::format("expected low <= high{}, got low {} > high {}", which,
                                     p.low[j], p.high[j]));
    }
  }
  return p;
}

/// a * b, or kMaxSweepRuns + 1 when it exceeds kMaxSweepRuns (no overflow).
size_t CappedProduct(size_t a, size_t b) {
  if (a != 0 && b > (kMaxSweepRuns + 1) / a) return kMaxSweepRuns + 1;
  return std::min(a * b, kMaxSweepRuns + 1);
}

/// One line of YAML text for a drawn number or list: the shortest text that reads back to
/// the same double (YamlNumber), so that the override reproduces the run bit for bit.
std::string DrawText(const SweepUniform& u, const double* x) {
  if (!u.is_list) return YamlNumber(x[0]).Scalar();
  return FlowText(YamlList(x, static_cast<int>(u.low.size())));
}

/// The value of a drawn component x at level l: centre + l x (monte_carlo.levels), or x.
double Leveled(const SweepMonteCarlo& mc, size_t u, size_t j, double level, double x) {
  return mc.levels.empty() ? x : mc.Centre(u, j) + level * x;
}

/// The run's overrides with the Monte Carlo values replaced by all low (or all high) bounds;
/// with levels, at the largest level.
SweepRun AtBounds(const Sweep& sweep, const SweepRun& run, bool high) {
  const SweepMonteCarlo& mc = sweep.monte_carlo;
  const double level =
      mc.levels.empty() ? 1.0 : *std::max_element(mc.levels.begin(), mc.levels.end());
  SweepRun r = run;
  size_t u = 0;
  for (RunOverride& o : r.overrides) {
    if (o.origin.rfind("monte_carlo.", 0) != 0) continue;
    const SweepUniform& p = mc.uniform[u];
    std::vector<double> x = high ? p.high : p.low;
    for (size_t j = 0; j < x.size(); ++j) x[j] = Leveled(mc, u, j, level, x[j]);
    o.text = p.key + "=" + DrawText(p, x.data());
    ++u;
  }
  return r;
}

/// An InputError of a run's scenario as an error of the sweep file: the key of the grid,
/// Monte Carlo or `set` entry whose override it is about (or "--set KEY" for the command
/// line's), else the base scenario.
InputError SweepInputError(const Sweep& sweep, const SweepRun& run, const InputError& e,
                           const std::string& which) {
  if (const auto k = e.where() == "--set" ? OverrideOf(run.overrides, e.key()) : std::nullopt) {
    const std::string okey = OverrideKey(run.overrides[*k].text);
    const std::string& origin = run.overrides[*k].origin;
    if (origin == "--set") {
      return InputError("--set", e.key(), fmt::format("{} ({})", e.message(), which));
    }
    const std::string key = origin == "set" ? "set." + okey : origin;
    const std::string detail = e.key() != okey ? e.key() + ": " : "";
    return InputError(
        sweep.file, key,
        fmt::format("{}{} ({}: --set {})", detail, e.message(), which, run.overrides[*k].text));
  }
  return InputError(sweep.file, "base", fmt::format("{} ({})", e.what(), which));
}

void CheckRun(const Sweep& sweep, const SweepRun& run, const std::string& which,
              bool allow_forbidden = false) {
  try {
    const Scenario s = LoadScenario(sweep.base, OverrideTexts(run.overrides));
    BuildScenario(s);  // design rules, vehicle checks: everything short of running
  } catch (const InputError& e) {
    if (allow_forbidden && IsForbiddenTrackingPoint(e)) return;  // reported, not run
    throw SweepInputError(sweep, run, e, which);
  } catch (const ConfigError& e) {
    throw InputError(sweep.file, "base", fmt::format("{} ({})", e.what(), which));
  }
}

/// The metrics of a run accumulated as its samples come (Simulator::Run into a sink): a sweep
/// writes no timeseries, and the paper task's log alone is 15 MB a run, written and read once.
class MetricsSink final : public SampleSink {
 public:
  MetricsSink(double dt, double from_s) noexcept : metrics_(dt, from_s) {}
  void Put(const Sample& s) noexcept override { metrics_.Add(s); }
  const MetricsAccumulator& metrics() const noexcept { return metrics_; }

 private:
  MetricsAccumulator metrics_;
};

/// A sweep's run: RunScenario's build and simulation (handy/io/run.h) with the metrics of the
/// same samples in the same order, so they are RunScenario's bit for bit, but no log kept.
void RunForMetrics(const Scenario& scenario, const std::atomic<bool>* stop, SweepRunOutcome* o) {
  BuiltScenario b = BuildScenario(scenario);
  Simulator& sim = *b.simulator;
  MetricsSink sink(b.sim.dt, scenario.simulation.metrics_from);
  const auto start = std::chrono::steady_clock::now();
  const SimulationStatus st = sim.Run(sink, nullptr, nullptr, stop);
  o->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o->simulated = true;
  o->status = st;
  if (st != SimulationStatus::kFinished && st != SimulationStatus::kInterrupted)
    o->message = sim.message();
  o->solution = b.solution.name;
  o->metrics = sink.metrics().Finish(st == SimulationStatus::kFinished ? LastSample::kFinalState
                                                                       : LastSample::kApplied);
  o->metrics.steps = sim.step_index();
  o->metrics.sim_time_s = sim.time();
  o->steps_per_second =
      o->wall_time_s > 0.0 ? static_cast<double>(o->metrics.steps) / o->wall_time_s : 0.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::vector<std::string> SweepUniform::Columns() const {
  if (!is_list) return {key};
  std::vector<std::string> c;
  for (size_t j = 0; j < low.size(); ++j) c.push_back(fmt::format("{}[{}]", key, j));
  return c;
}

size_t SweepMonteCarlo::Components() const {
  size_t n = 0;
  for (const SweepUniform& u : uniform) n += u.low.size();
  return n;
}

double SweepMonteCarlo::Centre(size_t u, size_t j) const {
  for (const SweepCentre& c : centre)
    if (c.key == uniform.at(u).key) return c.values.at(j);
  return 0.0;
}

size_t Sweep::GridPoints() const {
  size_t n = 1;
  for (const SweepGridAxis& a : grid) n = CappedProduct(n, a.values.size());
  return n;
}

size_t Sweep::SamplesPerPoint() const { return monte_carlo.samples == 0 ? 1 : monte_carlo.samples; }

size_t SweepResult::Finished() const {
  return static_cast<size_t>(std::count_if(runs.begin(), runs.end(),
                                           [](const SweepRunOutcome& o) { return o.finished(); }));
}

size_t SweepResult::Forbidden() const {
  return static_cast<size_t>(std::count_if(runs.begin(), runs.end(),
                                           [](const SweepRunOutcome& o) { return o.forbidden; }));
}

Sweep LoadSweep(const std::string& path, const std::vector<std::string>& cli_overrides) {
  YamlReader r = detail::OpenBatchFile(path);
  Sweep sweep;
  sweep.file = path;
  sweep.name = detail::FolderNameAt(r, "name", "name");
  sweep.description = r.String("description", "");
  if (r.Has("success_max_error")) {
    const YAML::Node n = r.Get("success_max_error");
    double x = 0.0;
    if (!ScalarNumber(n, &x) || !(x > 0.0)) {
      throw r.Expected("success_max_error", "a number > 0 [m] (.inf: every finished run)", n);
    }
    sweep.success_max_error = x;
  }
  sweep.base = detail::ScenarioFileAt(r, "base", fs::path(path).parent_path());
  sweep.set = SetOverrides(r, "set");
  for (const std::string& kv : sweep.set) {
    if (kv.find(';') != std::string::npos) {
      throw r.Error("set." + OverrideKey(kv),
                    "a value cannot hold ';' (the separator of the "
                    "overrides column of runs.csv)");
    }
  }

  if (r.Has("grid")) {
    YamlReader g = r.Map("grid");
    for (const auto& kv : g.node()) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (key.empty()) throw g.Error("", "expected dotted keys, got " + DescribeNode(kv.first));
      CheckDottedKey(g, key);
      const YAML::Node values = g.Get(key);
      if (!values.IsSequence() || values.size() == 0) {
        throw g.Expected(key, "a non-empty list of values", values);
      }
      SweepGridAxis axis;
      axis.key = key;
      // One column per component when every value is a list of numbers of the same length.
      size_t components = 0;
      bool numeric_lists = true;
      for (size_t v = 0; v < values.size(); ++v) {
        const YAML::Node value = values[v];
        const std::string text = FlowText(value);
        if (text.find(';') != std::string::npos) {
          throw g.Error(fmt::format("{}[{}]", key, v),
                        "a value cannot hold ';' (the separator of the overrides column)");
        }
        if (std::find(axis.values.begin(), axis.values.end(), text) != axis.values.end()) {
          throw g.Error(fmt::format("{}[{}]", key, v), "duplicate value " + text);
        }
        axis.values.push_back(text);
        bool numbers = value.IsSequence() && value.size() > 0 &&
                       (components == 0 || value.size() == components);
        for (size_t j = 0; numbers && j < value.size(); ++j) {
          double unused = 0.0;
          numbers = ScalarNumber(value[j], &unused);
        }
        numeric_lists = numeric_lists && numbers;
        if (numbers) components = value.size();
      }
      if (numeric_lists) {
        for (size_t j = 0; j < components; ++j)
          axis.columns.push_back(fmt::format("{}[{}]", key, j));
        for (size_t v = 0; v < values.size(); ++v) {
          std::vector<std::string> row;
          for (size_t j = 0; j < components; ++j) row.push_back(values[v][j].Scalar());
          axis.cells.push_back(std::move(row));
        }
      } else {
        axis.columns.push_back(key);
        for (const std::string& text : axis.values) axis.cells.push_back({text});
      }
      sweep.grid.push_back(std::move(axis));
    }
    g.Done();
  }

  if (auto mc = r.OptionalMap("monte_carlo")) {
    if (!mc->Has("samples")) throw mc->Error("samples", "missing required key (an integer >= 1)");
    sweep.monte_carlo.samples = static_cast<size_t>(mc->Integer("samples", 1, 1));
    if (mc->Has("seed")) {
      const YAML::Node n = mc->Get("seed");
      bool ok = n.IsScalar() && n.Tag() != "!";
      if (ok) {
        try {
          sweep.monte_carlo.seed = n.as<uint64_t>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) throw mc->Expected("seed", "an integer >= 0 (at most 2^64 - 1)", n);
    }
    YamlReader u = mc->Map("uniform");
    for (const auto& kv : u.node()) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (key.empty()) throw u.Error("", "expected dotted keys, got " + DescribeNode(kv.first));
      CheckDottedKey(u, key);
      for (const SweepGridAxis& a : sweep.grid) {
        if (KeyUnder(key, a.key) || KeyUnder(a.key, key)) {
          throw u.Error(key, "also swept by grid." + a.key +
                                 " (a key is either on the grid or "
                                 "drawn, not both)");
        }
      }
      sweep.monte_carlo.uniform.push_back(ParseUniform(u, key, u.Get(key)));
    }
    if (sweep.monte_carlo.uniform.empty()) {
      throw u.Error("", "expected at least one KEY: [low, high] to draw");
    }
    u.Done();
    sweep.monte_carlo.common_draws = mc->Bool("common_draws", false);
    if (mc->Has("levels")) {
      const YAML::Node n = mc->Get("levels");
      if (!n.IsSequence() || n.size() == 0) {
        throw mc->Expected("levels", "a non-empty list of numbers >= 0 (the error levels)", n);
      }
      SweepGridAxis axis;
      axis.key = "level";
      axis.is_level = true;
      axis.columns = {"level"};
      for (size_t v = 0; v < n.size(); ++v) {
        const std::string key = fmt::format("levels[{}]", v);
        const double l = FiniteNumber(*mc, key, n[v], "a finite number >= 0 (an error level)");
        if (l < 0.0) throw mc->Expected(key, "a finite number >= 0 (an error level)", n[v]);
        const std::string text = YamlNumber(l).Scalar();
        if (std::find(axis.values.begin(), axis.values.end(), text) != axis.values.end()) {
          throw mc->Error(key, "duplicate level " + text);
        }
        sweep.monte_carlo.levels.push_back(l);
        axis.values.push_back(text);
        axis.cells.push_back({text});
      }
      for (const SweepGridAxis& a : sweep.grid) {
        if (a.key == "level") {
          throw mc->Error("levels", "the grid has a key 'level', the name of the levels' axis");
        }
      }
      sweep.grid.push_back(std::move(axis));
    }
    if (auto c = mc->OptionalMap("centre")) {
      if (sweep.monte_carlo.levels.empty()) {
        throw mc->Error("centre", "only with monte_carlo.levels (the value at level 0)");
      }
      for (const auto& kv : c->node()) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
        const auto it =
            std::find_if(sweep.monte_carlo.uniform.begin(), sweep.monte_carlo.uniform.end(),
                         [&](const SweepUniform& p) { return p.key == key; });
        if (it == sweep.monte_carlo.uniform.end()) {
          throw c->Error(key, "expected a key of monte_carlo.uniform");
        }
        const YAML::Node n = c->Get(key);
        SweepCentre centre;
        centre.key = key;
        const std::string what =
            it->is_list
                ? fmt::format("a list of {} finite numbers, as the key's bounds", it->low.size())
                : "a finite number, as the key's bounds";
        if (it->is_list) {
          if (!n.IsSequence() || n.size() != it->low.size()) throw c->Expected(key, what, n);
          for (size_t j = 0; j < n.size(); ++j)
            centre.values.push_back(FiniteNumber(*c, fmt::format("{}[{}]", key, j), n[j], what));
        } else {
          centre.values.push_back(FiniteNumber(*c, key, n, what));
        }
        sweep.monte_carlo.centre.push_back(std::move(centre));
      }
      c->Done();
    }
    mc->Done();
  }
  r.Done();

  if (sweep.grid.empty() && sweep.monte_carlo.samples == 0) {
    throw r.Error("grid",
                  "expected a grid of values or a monte_carlo section (or both); the "
                  "sweep has neither");
  }
  const size_t total = CappedProduct(sweep.GridPoints(), sweep.SamplesPerPoint());
  if (total > kMaxSweepRuns) {
    throw r.Error(sweep.monte_carlo.samples ? "monte_carlo.samples" : "grid",
                  fmt::format("the sweep expands to more than {} runs (grid points times "
                              "samples); split it",
                              kMaxSweepRuns));
  }
  for (const std::string& kv : cli_overrides) {
    if (kv.find(';') != std::string::npos) {
      throw InputError("--set", OverrideKey(kv),
                       "a sweep's override cannot hold ';' (the separator of the overrides "
                       "column of runs.csv)");
    }
  }
  sweep.cli_overrides = cli_overrides;
  return sweep;
}

std::vector<double> SweepDraws(const SweepMonteCarlo& mc, size_t index) {
  std::vector<double> x;
  if (mc.samples == 0) return x;
  // A generator per run, seeded with the seed and the run index only (32-bit halves through
  // std::seed_seq), so that a run's draws do not depend on the other runs or on the threads.
  const uint64_t i = index;
  std::seed_seq seq{static_cast<uint32_t>(mc.seed), static_cast<uint32_t>(mc.seed >> 32),
                    static_cast<uint32_t>(i), static_cast<uint32_t>(i >> 32)};
  std::mt19937_64 gen(seq);
  x.reserve(mc.Components());
  for (const SweepUniform& u : mc.uniform) {
    for (size_t j = 0; j < u.low.size(); ++j) {
      const double lo = u.low[j], hi = u.high[j];
      if (std::isfinite(hi - lo)) {
        std::uniform_real_distribution<double> d(lo, hi);
        x.push_back(d(gen));
      } else {
        // high - low overflows (e.g. [-1e308, 1e308]): the same canonical draw u in [0, 1)
        // (one generate_canonical, as uniform_real_distribution takes), mixed as
        // lo (1 - u) + hi u, whose terms stay finite.
        const double t = std::generate_canonical<double, std::numeric_limits<double>::digits>(gen);
        x.push_back(std::clamp(lo * (1.0 - t) + hi * t, lo, hi));
      }
    }
  }
  return x;
}

std::vector<SweepRun> ExpandSweep(const Sweep& sweep) {
  const size_t n = sweep.RunCount();
  if (n > kMaxSweepRuns) throw std::invalid_argument("ExpandSweep: too many runs");
  const size_t samples = sweep.SamplesPerPoint();
  std::vector<SweepRun> runs(n);
  for (size_t i = 0; i < n; ++i) {
    SweepRun& run = runs[i];
    run.index = i;
    run.point = i / samples;
    run.sample = i % samples;
    // The grid point's value of each key: mixed radix, the last key fastest.
    run.grid_choice.assign(sweep.grid.size(), 0);
    size_t p = run.point;
    for (size_t a = sweep.grid.size(); a-- > 0;) {
      run.grid_choice[a] = p % sweep.grid[a].values.size();
      p /= sweep.grid[a].values.size();
    }
    const SweepMonteCarlo& mc = sweep.monte_carlo;
    if (!mc.levels.empty()) run.level = mc.levels[run.grid_choice.back()];
    run.draws = SweepDraws(mc, mc.common_draws ? run.sample : i);
    for (size_t u = 0, at = 0; u < mc.uniform.size(); ++u)
      for (size_t j = 0; j < mc.uniform[u].low.size(); ++j, ++at)
        run.draws[at] = Leveled(mc, u, j, run.level, run.draws[at]);

    auto add = [&run](std::string kv, std::string origin) {
      run.overrides.push_back({std::move(kv), std::move(origin)});
    };
    add("name=" + FlowText(YAML::Node(fmt::format("{}-{}", sweep.name, i))), "name");
    for (const std::string& kv : sweep.set) add(kv, "set");
    for (size_t a = 0; a < sweep.grid.size(); ++a) {
      const SweepGridAxis& axis = sweep.grid[a];
      if (axis.is_level) continue;  // scales the draws, sets no key
      add(axis.key + "=" + axis.values[run.grid_choice[a]], "grid." + axis.key);
    }
    size_t at = 0;
    for (const SweepUniform& u : sweep.monte_carlo.uniform) {
      add(u.key + "=" + DrawText(u, run.draws.data() + at), "monte_carlo.uniform." + u.key);
      at += u.low.size();
    }
    for (const std::string& kv : sweep.cli_overrides) add(kv, "--set");
  }
  return runs;
}

void ValidateSweep(const Sweep& sweep, const std::vector<SweepRun>& runs, bool allow_forbidden) {
  if (runs.size() != sweep.RunCount()) {
    throw std::invalid_argument("ValidateSweep: the runs of ExpandSweep(sweep) expected");
  }
  // The bounds first: a bad bound is reported as such, whatever the first draws are.
  if (sweep.monte_carlo.samples > 0) {
    CheckRun(sweep, AtBounds(sweep, runs[0], false), "every Monte Carlo key at its low bound");
    CheckRun(sweep, AtBounds(sweep, runs[0], true), "every Monte Carlo key at its high bound");
  }
  const size_t samples = sweep.SamplesPerPoint();
  const size_t points = sweep.GridPoints();
  for (size_t p = 0; p < points; ++p) {
    const SweepRun& run = runs[p * samples];
    CheckRun(sweep, run,
             sweep.grid.empty() ? fmt::format("run {}", run.index)
                                : fmt::format("grid point {} of {}, {}, run {}", p + 1, points,
                                              SweepGridLabel(sweep, run), run.index),
             allow_forbidden);
  }
}

SweepRunOutcome RunSweepRun(const Sweep& sweep, const SweepRun& run, const SweepOptions& options) {
  SweepRunOutcome o;
  try {
    Scenario scenario = LoadScenario(sweep.base, OverrideTexts(run.overrides));
    scenario.batch_run = run.index;  // its own noise seed
    RunForMetrics(scenario, options.stop, &o);
  } catch (const InputError& e) {
    // The builder throws a design rule broken by E before anything is simulated.
    o.forbidden = options.report_forbidden && IsForbiddenTrackingPoint(e);
    o.message = o.forbidden ? e.message() : e.what();
  } catch (const std::exception& e) {
    o.message = e.what();
  } catch (...) {
    o.message = "unknown error";
  }
  return o;
}

SweepRunOutcome SweepRowOutcome(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                const std::string& row, size_t* index) {
  detail::SweepRows rows = detail::ParseSweepRows(sweep, runs, RunsCsvHeader(sweep) + row, "row");
  for (size_t i = 0; i < rows.outcomes.size(); ++i) {
    if (!rows.outcomes[i]) continue;
    *index = i;
    return std::move(*rows.outcomes[i]);
  }
  throw InputError("row", "", "expected a row of runs.csv, got " + QuotedText(row, 80));
}

SweepResult RunSweep(const Sweep& sweep, const std::vector<SweepRun>& runs,
                     const fs::path& out_dir_in, const SweepOptions& options) {
  if (runs.size() != sweep.RunCount()) {
    throw std::invalid_argument("RunSweep: the runs of ExpandSweep(sweep) expected");
  }
  const fs::path out_dir = Normalized(out_dir_in);
  detail::SweepFolderInfo info;
  info.sweep_file = sweep.file;
  info.base = sweep.base;
  info.cli_overrides = sweep.cli_overrides;
  info.runs = runs.size();
  const SweepShard& shard = options.shard;
  if (shard.count == 0 || shard.index >= shard.count) {
    throw std::invalid_argument("RunSweep: a shard i/N with 0 <= i < N expected");
  }
  info.shard_index = shard.index;
  info.shard_count = shard.count;

  SweepResult result;
  result.out_dir = out_dir;
  result.runs.resize(runs.size());
  std::vector<size_t> todo;                 // the runs this call runs, in index order
  std::vector<char> ended(runs.size(), 0);  // per run: it has a row (finished or failed)
  // Refused before any run, not after: a bad folder, another sweep's, one being written.
  std::optional<detail::SweepFolder> folder;
  if (options.resume) {
    detail::SweepRows previous;
    folder.emplace(detail::SweepFolder::Resume(out_dir, sweep, runs, info, &previous));
    for (size_t i = 0; i < runs.size(); ++i) {
      if (!shard.Contains(i)) continue;
      if (previous.outcomes[i]) {
        result.runs[i] = std::move(*previous.outcomes[i]);
        ended[i] = 1;
        ++result.resumed;
      } else {
        todo.push_back(i);
      }
    }
    if (folder->complete()) {
      result.already_complete = true;
      return result;
    }
  } else {
    folder.emplace(detail::SweepFolder::Create(out_dir, options.force, sweep, info));
    for (size_t i = shard.index; i < runs.size(); i += shard.count) todo.push_back(i);
  }
  const YamlFileCache files;  // every run loads the same base and vehicle files: parsed once
  const auto start = std::chrono::steady_clock::now();
  TestPause("sweep-start");  // tests/app/sweep_resume_test.cc kills the sweep here
  size_t done = 0, failed = 0;
  std::atomic<bool> write_failed{false};

  // A run that ended: on disk before it counts as done (a kill from now on keeps it).
  std::mutex ended_mutex;
  const SweepRunEnded ended_run = [&](size_t i, SweepRunOutcome&& o) {
    if (!folder->Append(RunsCsvRow(sweep, runs[i], o))) {
      write_failed = true;
      return false;
    }
    size_t rows = 0;
    {
      std::lock_guard<std::mutex> lock(ended_mutex);
      result.runs[i] = std::move(o);
      ended[i] = 1;
      rows = ++done;
      failed += result.runs[i].finished() ? 0 : 1;
      if (options.progress) {
        options.progress(
            done, todo.size(), failed,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    }
    TestPause("row");  // tests/app/signals_test.cc signals the sweep here (its first row)
    if (TestPauseSet(fmt::format("row-{}", rows).c_str())) {
      TestPause(fmt::format("row-{}", rows).c_str());  // tests kill it after its N-th row
    }
    return !(options.stop && options.stop->load());
  };
  if (options.executor) {
    result.jobs = options.executor(todo, ended_run);
  } else {
    result.jobs = static_cast<int>(detail::ForEachIndex(todo.size(), options.jobs, [&](size_t k) {
      if ((options.stop && options.stop->load()) || write_failed.load()) return;  // start nothing
      SweepRunOutcome o = RunSweepRun(sweep, runs[todo[k]], options);
      if (o.simulated && o.status == SimulationStatus::kInterrupted) return;  // not a row
      ended_run(todo[k], std::move(o));
    }));
  }
  result.jobs = std::max(result.jobs, 1);
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (write_failed) {
    // The rows on disk stay: --resume completes the folder once the cause is fixed.
    throw std::runtime_error(folder->error() + " (the sweep stopped; '--resume " +
                             out_dir.string() + "' completes it)");
  }

  if (options.stop && options.stop->load()) {
    // Keep what is done: runs.csv holds the rows of the runs that ended, in the order they
    // ended; the folder is marked interrupted and resumable.
    result.interrupted = true;
    result.kept = static_cast<size_t>(std::count(ended.begin(), ended.end(), 1));
    folder->MarkInterrupted(
        fmt::format("# Sweep {}: interrupted\n\nThe sweep was interrupted after {} of {} "
                    "runs had ended; runs.csv holds those runs only (its index column "
                    "says which), and no statistics were computed. `handy sweep {} --resume "
                    "{}` runs the others.\n",
                    sweep.name, result.kept, runs.size(), sweep.file, out_dir.string()));
    return result;
  }
  if (shard.Whole()) {
    folder->Complete(RunsCsv(sweep, runs, result), SweepSummaryMarkdown(sweep, runs, result),
                     SweepSummaryJson(sweep, runs, result), result.wall_time_s, result.jobs);
  } else {
    // A shard: its rows in index order; the statistics are the merge's.
    std::string csv = RunsCsvHeader(sweep);
    size_t finished = 0;
    for (size_t i = shard.index; i < runs.size(); i += shard.count) {
      csv += RunsCsvRow(sweep, runs[i], result.runs[i]);
      finished += result.runs[i].finished() ? 1 : 0;
    }
    const size_t n = shard.Runs(runs.size());
    folder->Complete(
        csv,
        fmt::format("# Sweep {}: shard {}/{}\n\nThis folder holds shard {} of {} of the sweep "
                    "(`{}`): its {} runs (index {} modulo {}), {} finished, {} failed; "
                    "runs.csv has their rows. `handy merge` of the {} shard folders writes the "
                    "statistics and the figure of the whole sweep.\n",
                    sweep.name, shard.index, shard.count, shard.index, shard.count, sweep.file, n,
                    shard.index, shard.count, finished, n - finished, shard.count),
        "", result.wall_time_s, result.jobs);
  }
  return result;
}

SweepShard ParseSweepShard(const std::string& text) {
  const std::string expected =
      "expected i/N, shard i of N with 0 <= i < N (e.g. 0/4 .. 3/4), got " + QuotedText(text);
  const size_t slash = text.find('/');
  SweepShard s;
  auto integer = [](std::string_view t, size_t* x) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), *x);
    return !t.empty() && ec == std::errc() && end == t.data() + t.size();
  };
  if (slash == std::string::npos || !integer(std::string_view(text).substr(0, slash), &s.index) ||
      !integer(std::string_view(text).substr(slash + 1), &s.count)) {
    throw InputError("--shard", "", expected);
  }
  if (s.count == 0) throw InputError("--shard", "", "N must be at least 1: " + expected);
  if (s.count > kMaxSweepRuns) {
    throw InputError("--shard", "",
                     fmt::format("N must be at most {}: {}", kMaxSweepRuns, expected));
  }
  if (s.index >= s.count) throw InputError("--shard", "", "i must be below N: " + expected);
  return s;
}

std::string ResolvedSweepYaml(const Sweep& sweep) {
  YAML::Node n(YAML::NodeType::Map);
  n["name"] = sweep.name;
  n["description"] = sweep.description;
  if (std::isfinite(sweep.success_max_error))
    n["success_max_error"] = YamlNumber(sweep.success_max_error);
  n["base"] = fs::absolute(sweep.base).lexically_normal().string();
  YAML::Node set(YAML::NodeType::Map);
  for (const std::string& kv : sweep.set) {
    const Override o = ParseOverride(kv);
    set[o.key] = YAML::Load(o.value);
  }
  n["set"] = set;
  YAML::Node grid(YAML::NodeType::Map);
  for (const SweepGridAxis& a : sweep.grid) {
    if (a.is_level) continue;  // monte_carlo.levels
    YAML::Node values(YAML::NodeType::Sequence);
    for (const std::string& v : a.values) values.push_back(YAML::Load(v));
    values.SetStyle(YAML::EmitterStyle::Flow);
    grid[a.key] = values;
  }
  n["grid"] = grid;
  std::string header = "# Resolved sweep (every key explicit) of " + sweep.file + ".\n";
  if (sweep.monte_carlo.samples > 0) {
    YAML::Node mc(YAML::NodeType::Map);
    mc["samples"] = sweep.monte_carlo.samples;
    mc["seed"] = sweep.monte_carlo.seed;
    YAML::Node uniform(YAML::NodeType::Map);
    for (const SweepUniform& u : sweep.monte_carlo.uniform) {
      YAML::Node bounds(YAML::NodeType::Sequence);
      if (u.is_list) {
        bounds.push_back(YamlList(u.low.data(), static_cast<int>(u.low.size())));
        bounds.push_back(YamlList(u.high.data(), static_cast<int>(u.high.size())));
      } else {
        bounds.push_back(YamlNumber(u.low[0]));
        bounds.push_back(YamlNumber(u.high[0]));
      }
      bounds.SetStyle(YAML::EmitterStyle::Flow);
      uniform[u.key] = bounds;
    }
    mc["uniform"] = uniform;
    if (sweep.monte_carlo.common_draws) mc["common_draws"] = true;
    if (!sweep.monte_carlo.levels.empty()) {
      mc["levels"] = YamlList(sweep.monte_carlo.levels.data(),
                              static_cast<int>(sweep.monte_carlo.levels.size()));
      YAML::Node centre(YAML::NodeType::Map);
      for (const SweepCentre& c : sweep.monte_carlo.centre) {
        const SweepUniform& u =
            *std::find_if(sweep.monte_carlo.uniform.begin(), sweep.monte_carlo.uniform.end(),
                          [&](const SweepUniform& p) { return p.key == c.key; });
        centre[c.key] = u.is_list ? YamlList(c.values.data(), static_cast<int>(c.values.size()))
                                  : YamlNumber(c.values[0]);
      }
      if (centre.size() > 0) mc["centre"] = centre;
    }
    n["monte_carlo"] = mc;
  } else {
    header += "# No monte_carlo: one run per grid point.\n";
  }
  for (const std::string& kv : sweep.cli_overrides)
    header +=
        "# Command-line override (every run, after the grid and the draws): --set " + kv + "\n";
  return header + EmitYaml(n);
}

}  // namespace handy::io
