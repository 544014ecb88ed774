// The sweep's statistics and report writers (include/handy/io/sweep_report.h): runs.csv,
// summary.md and summary.json from the outcomes of RunSweep (src/io/sweep.cc, which reads the
// sweep file, expands and runs it).
#include "handy/io/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

namespace handy::io {
namespace {

/// Single-quoted for a POSIX shell unless every character is safe as it is.
std::string ShellQuote(const std::string& s) {
  const bool safe = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("_-./=+:,@%").find(c) != std::string_view::npos;
  });
  if (safe) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

/// "12.34", or "1.23e+05" when large (a diverged run stays readable).
std::string Num(double x, int decimals = 2) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  if (std::abs(x) >= 1e5) return fmt::format("{:.3g}", x);
  return fmt::format("{:.{}f}", x, decimals);
}

/// The runs.csv columns of a run before the metrics (kMetricFields).
struct RunColumn {
  const char* name;
  double (*value)(const SweepRunOutcome&);
};
constexpr RunColumn kRunColumns[] = {
    {"sim_time_s", [](const SweepRunOutcome& o) { return o.metrics.sim_time_s; }},
    {"wall_time_s", [](const SweepRunOutcome& o) { return o.wall_time_s; }},
    {"steps_per_second", [](const SweepRunOutcome& o) { return o.steps_per_second; }},
};

/// The summary key of a metric: in the tables' unit ("max_abs_e_x_m" -> "max_abs_e_x_mm").
std::string StatKey(const MetricField& f) {
  const std::string key(f.key);
  if (f.unit == "mm" && key.size() > 2 && key.compare(key.size() - 2, 2, "_m") == 0) {
    return key + "m";
  }
  return key;
}

double PeakPositionErrorMm(const Metrics& m) {
  return 1e3 * std::max({m.max_abs_e_x_m, m.max_abs_e_y_m, m.max_abs_e_z_m});
}

size_t FailedCount(const SweepResult& r) { return r.runs.size() - r.Finished() - r.Forbidden(); }

/// The runs simulated by this command over its wall time (a resumed sweep's earlier runs left
/// out).
double RunsPerSecond(const SweepResult& r) {
  return r.wall_time_s > 0.0 ? static_cast<double>(r.runs.size() - r.resumed) / r.wall_time_s : 0.0;
}

/// The worst run over every group, if any run finished.
const SweepGroup* WorstGroup(const std::vector<SweepGroup>& groups, const SweepResult& result) {
  const SweepGroup* worst = nullptr;
  for (const SweepGroup& g : groups) {
    if (!g.has_worst) continue;
    if (!worst || PeakPositionErrorMm(result.runs[g.worst].metrics) >
                      PeakPositionErrorMm(result.runs[worst->worst].metrics)) {
      worst = &g;
    }
  }
  return worst;
}
}  // namespace

std::string SweepGridLabel(const Sweep& sweep, const SweepRun& run) {
  if (sweep.grid.empty()) return "all runs";
  std::string s;
  for (size_t a = 0; a < sweep.grid.size(); ++a) {
    s += (a ? ", " : "") + sweep.grid[a].key + "=" + sweep.grid[a].values[run.grid_choice[a]];
  }
  return s;
}

double SweepQuantity::Value(const Metrics& m) const {
  return field ? field->Scaled(m) : PeakPositionErrorMm(m);
}

const std::vector<SweepQuantity>& SweepQuantities() {
  static const std::vector<SweepQuantity> q = [] {
    std::vector<SweepQuantity> list;
    for (const MetricField& f : kMetricFields) {
      if (!(f.shown & kInSummaries)) continue;
      list.push_back({StatKey(f), f.Heading(), &f});
      if (f.key == "max_abs_e_z_m") {
        list.push_back({"max_abs_e_xyz_mm", "peak position error (largest of x, y, z) [mm]"});
      }
    }
    // The thrust effort too (not in the printed summaries): robustness studies compare it.
    for (const MetricField& f : kMetricFields)
      if (f.key == "thrust_effort_N2s") list.push_back({StatKey(f), f.Heading(), &f});
    return list;
  }();
  return q;
}

size_t SweepQuantityIndex(std::string_view key) {
  const std::vector<SweepQuantity>& q = SweepQuantities();
  for (size_t i = 0; i < q.size(); ++i)
    if (q[i].key == key) return i;
  throw std::invalid_argument("no sweep quantity " + std::string(key));
}

double SweepPercentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty() || !(p > 0.0 && p <= 100.0)) {
    throw std::invalid_argument("SweepPercentile: a non-empty sample and p in (0, 100]");
  }
  const double n = static_cast<double>(sorted.size());
  const size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * n));  // 1-based, >= 1
  return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

std::vector<SweepGroup> SummarizeSweep(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                       const SweepResult& result) {
  const size_t samples = sweep.SamplesPerPoint();
  const std::vector<SweepQuantity>& quantities = SweepQuantities();
  std::vector<SweepGroup> groups;
  for (size_t p = 0; p * samples < runs.size(); ++p) {
    SweepGroup g;
    g.point = p;
    g.label = SweepGridLabel(sweep, runs[p * samples]);
    std::vector<size_t> finished, ranked;  // ranked: every run but the forbidden ones
    const size_t xyz = SweepQuantityIndex("max_abs_e_xyz_mm");
    for (size_t i = p * samples; i < (p + 1) * samples && i < runs.size(); ++i) {
      ++g.runs;
      const SweepRunOutcome& o = result.runs[i];
      if (o.finished()) finished.push_back(i);
      if (o.forbidden) ++g.forbidden;
      if (!o.forbidden) ranked.push_back(i);
      // Success: finished, and the peak position error (mm) within success_max_error (m).
      if (o.finished() && quantities[xyz].Value(o.metrics) <= 1e3 * sweep.success_max_error) {
        ++g.succeeded;
      }
    }
    g.finished = finished.size();
    for (const SweepQuantity& q : quantities) {
      SweepStat s;
      s.count = finished.size();
      if (s.count > 0) {
        double sum = 0.0;
        s.min = std::numeric_limits<double>::infinity();
        s.max = -std::numeric_limits<double>::infinity();
        for (size_t i : finished) {
          const double x = q.Value(result.runs[i].metrics);
          sum += x;
          s.min = std::min(s.min, x);
          s.max = std::max(s.max, x);
        }
        s.mean = sum / static_cast<double>(s.count);
        if (s.count > 1) {
          double ss = 0.0;
          for (size_t i : finished) {
            const double d = q.Value(result.runs[i].metrics) - s.mean;
            ss += d * d;
          }
          s.stddev = std::sqrt(ss / static_cast<double>(s.count - 1));
        }
      }
      s.ranked = ranked.size();
      if (s.ranked > 0) {
        std::vector<double> x;
        for (size_t i : ranked) {
          x.push_back(result.runs[i].finished() ? q.Value(result.runs[i].metrics)
                                                : std::numeric_limits<double>::infinity());
        }
        std::sort(x.begin(), x.end());
        s.p05 = SweepPercentile(x, 5.0);
        s.p50 = SweepPercentile(x, 50.0);
        s.p95 = SweepPercentile(x, 95.0);
      }
      g.stats.push_back(s);
    }
    for (size_t i : finished) {
      if (!g.has_worst || PeakPositionErrorMm(result.runs[i].metrics) >
                              PeakPositionErrorMm(result.runs[g.worst].metrics)) {
        g.worst = i;
        g.has_worst = true;
      }
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

std::string ReproduceCommand(const Sweep& sweep, const SweepRun& run) {
  std::string cmd = "handy run " + ShellQuote(sweep.base);
  for (const std::string& kv : run.ReproducingOverrides()) cmd += " --set " + ShellQuote(kv);
  return cmd + " --out " + ShellQuote(fmt::format("out/{}-{}", sweep.name, run.index));
}

std::string RunsCsvHeader(const Sweep& sweep) {
  std::vector<std::string> header = {"index"};
  for (const SweepGridAxis& a : sweep.grid)
    for (const std::string& c : a.columns) header.push_back(c);
  for (const SweepUniform& u : sweep.monte_carlo.uniform)
    for (const std::string& c : u.Columns()) header.push_back(c);
  header.insert(header.end(), {"status", "message", "steps"});
  for (const RunColumn& c : kRunColumns) header.push_back(c.name);
  for (const MetricField& f : kMetricFields) header.emplace_back(f.key);
  header.push_back("overrides");
  std::string csv;
  for (size_t k = 0; k < header.size(); ++k) csv += (k ? "," : "") + CsvField(header[k]);
  return csv + "\n";
}

std::string RunsCsvRow(const Sweep& sweep, const SweepRun& run, const SweepRunOutcome& o) {
  std::string csv;
  auto out = std::back_inserter(csv);
  fmt::format_to(out, "{}", run.index);
  for (size_t a = 0; a < sweep.grid.size(); ++a)
    for (const std::string& cell : sweep.grid[a].cells[run.grid_choice[a]])
      fmt::format_to(out, ",{}", CsvField(cell));
  for (double x : run.draws) fmt::format_to(out, ",{}", x);  // shortest round-trip text
  fmt::format_to(out, ",{},{}", o.finished() ? "finished" : (o.forbidden ? "forbidden" : "failed"),
                 CsvField(o.message));
  if (o.simulated) {
    fmt::format_to(out, ",{}", o.metrics.steps);
    for (const RunColumn& c : kRunColumns) fmt::format_to(out, ",{}", c.value(o));
    for (const MetricField& f : kMetricFields) fmt::format_to(out, ",{}", f.Value(o.metrics));
  } else {
    csv += std::string(std::size(kRunColumns) + std::size(kMetricFields) + 1, ',');
  }
  fmt::format_to(std::back_inserter(csv), ",{}\n", CsvField(Join(run.ReproducingOverrides(), ";")));
  return csv;
}

std::string RunsCsv(const Sweep& sweep, const std::vector<SweepRun>& runs,
                    const SweepResult& result) {
  std::string csv = RunsCsvHeader(sweep);
  for (size_t i = 0; i < runs.size(); ++i) csv += RunsCsvRow(sweep, runs[i], result.runs[i]);
  return csv;
}

std::string SweepSummaryMarkdown(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                 const SweepResult& result) {
  const std::vector<SweepGroup> groups = SummarizeSweep(sweep, runs, result);
  const std::vector<SweepQuantity>& quantities = SweepQuantities();
  std::string md = fmt::format("# Sweep {}\n\n", sweep.name);
  if (!sweep.description.empty()) md += sweep.description + "\n\n";
  md += fmt::format(
      "Sweep file `{}`, base scenario `{}`: {} grid point{} x {} sample{} = {} runs, {} "
      "finished, {} failed{}; {:.1f} s with {} job{} ({:.2f} runs/s).\n\n",
      sweep.file, sweep.base, sweep.GridPoints(), sweep.GridPoints() == 1 ? "" : "s",
      sweep.SamplesPerPoint(), sweep.SamplesPerPoint() == 1 ? "" : "s", runs.size(),
      result.Finished(), FailedCount(result),
      result.Forbidden() > 0
          ? fmt::format(", {} forbidden by a design rule (not simulated)", result.Forbidden())
          : "",
      result.wall_time_s, result.jobs, result.jobs == 1 ? "" : "s", RunsPerSecond(result));
  if (!sweep.cli_overrides.empty()) {
    md += "Command-line overrides (every run, applied last): ";
    for (size_t k = 0; k < sweep.cli_overrides.size(); ++k)
      md += fmt::format("{}`{}`", k ? ", " : "", sweep.cli_overrides[k]);
    md += ".\n\n";
  }
  md +=
      "Each number is a peak over one run: errors of the tracking point E (e = eta_d - "
      "eta_E), the position error being the largest of the x, y and z peaks; roll is the "
      "vehicle's attitude. Mean, standard deviation (sample, n - 1), min and max are taken "
      "over the finished runs of each group; the median and 95th percentile (nearest rank) "
      "over all its runs, a failed run counted as infinite; `runs.csv` has every run.\n\n";
  const size_t xyz = SweepQuantityIndex("max_abs_e_xyz_mm");
  const size_t thrust = SweepQuantityIndex("max_thruster_force_N");
  md +=
      "| group | runs | finished | peak position error [mm] mean | std | max | peak thrust [N] "
      "mean | std | max | worst run |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SweepGroup& g : groups) {
    const SweepStat& e = g.stats[xyz];
    const SweepStat& t = g.stats[thrust];
    if (g.finished == 0) {
      md += fmt::format("| {} | {} | 0 | - | - | - | - | - | - | - |\n", g.label, g.runs);
      continue;
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", g.label, g.runs,
                      g.finished, Num(e.mean), Num(e.stddev), Num(e.max), Num(t.mean),
                      Num(t.stddev), Num(t.max), g.worst);
  }
  for (const SweepGroup& g : groups) {
    md += fmt::format("\n## {}\n\n{} runs, {} finished{}.\n\n", g.label, g.runs, g.finished,
                      std::isfinite(sweep.success_max_error)
                          ? fmt::format(", {} succeeded (peak position error <= {} mm)",
                                        g.succeeded, Num(1e3 * sweep.success_max_error, 1))
                          : "");
    if (g.finished == 0) continue;
    md +=
        "| quantity | mean | std | min | max | median | 95th pct |\n"
        "|---|---:|---:|---:|---:|---:|---:|\n";
    for (size_t k = 0; k < quantities.size(); ++k) {
      const SweepStat& s = g.stats[k];
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", quantities[k].label, Num(s.mean),
                        Num(s.stddev), Num(s.min), Num(s.max), Num(s.p50), Num(s.p95));
    }
    md += fmt::format("\nWorst run: {} (peak position error {} mm):\n\n    {}\n", g.worst,
                      Num(PeakPositionErrorMm(result.runs[g.worst].metrics)),
                      ReproduceCommand(sweep, runs[g.worst]));
  }
  if (const SweepGroup* w = WorstGroup(groups, result); w && groups.size() > 1) {
    md += fmt::format(
        "\n## Worst run of the sweep\n\nRun {} ({}), peak position error {} mm:\n\n"
        "    {}\n",
        w->worst, w->label, Num(PeakPositionErrorMm(result.runs[w->worst].metrics)),
        ReproduceCommand(sweep, runs[w->worst]));
  }
  if (FailedCount(result) > 0) {
    constexpr size_t kListed = 50;
    md += fmt::format("\n## Failed runs\n\n{} run{} failed{}:\n\n", FailedCount(result),
                      FailedCount(result) == 1 ? "" : "s",
                      FailedCount(result) > kListed ? fmt::format(" (the first {} below; "
                                                                  "runs.csv has them all)",
                                                                  kListed)
                                                    : "");
    size_t listed = 0;
    for (size_t i = 0; i < runs.size() && listed < kListed; ++i) {
      if (result.runs[i].finished() || result.runs[i].forbidden) continue;
      ++listed;
      md += fmt::format("- run {} ({}): {}\n", i, SweepGridLabel(sweep, runs[i]),
                        result.runs[i].message.empty() ? "(no message)" : result.runs[i].message);
    }
  }
  return md;
}

std::string SweepSummaryJson(const Sweep& sweep, const std::vector<SweepRun>& runs,
                             const SweepResult& result) {
  using Json = nlohmann::ordered_json;
  const std::vector<SweepGroup> groups = SummarizeSweep(sweep, runs, result);
  const std::vector<SweepQuantity>& quantities = SweepQuantities();
  auto worst_json = [&](size_t i) {
    Json w;
    w["index"] = i;
    w["max_abs_e_xyz_mm"] = PeakPositionErrorMm(result.runs[i].metrics);
    w["overrides"] = runs[i].ReproducingOverrides();
    w["command"] = ReproduceCommand(sweep, runs[i]);
    return w;
  };
  Json j;
  j["sweep"] = sweep.name;
  j["description"] = sweep.description;
  j["sweep_file"] = sweep.file;
  j["base"] = sweep.base;
  j["grid_keys"] = Json::array();
  for (const SweepGridAxis& a : sweep.grid) j["grid_keys"].push_back(a.key);
  j["monte_carlo_keys"] = Json::array();
  for (const SweepUniform& u : sweep.monte_carlo.uniform) j["monte_carlo_keys"].push_back(u.key);
  j["samples_per_point"] = sweep.SamplesPerPoint();
  j["success_max_error_m"] =
      std::isfinite(sweep.success_max_error) ? Json(sweep.success_max_error) : Json();
  j["cli_overrides"] = sweep.cli_overrides;
  j["runs"] = runs.size();
  j["finished"] = result.Finished();
  j["failed"] = FailedCount(result);
  if (result.Forbidden() > 0) j["forbidden"] = result.Forbidden();  // report_forbidden only
  j["wall_time_s"] = result.wall_time_s;
  j["runs_per_second"] = RunsPerSecond(result);
  j["jobs"] = result.jobs;
  j["groups"] = Json::array();
  for (const SweepGroup& g : groups) {
    Json gj;
    gj["point"] = g.point;
    gj["values"] = Json::object();
    const SweepRun& first = runs[g.point * sweep.SamplesPerPoint()];
    for (size_t a = 0; a < sweep.grid.size(); ++a)
      gj["values"][sweep.grid[a].key] = sweep.grid[a].values[first.grid_choice[a]];
    gj["label"] = g.label;
    gj["runs"] = g.runs;
    gj["finished"] = g.finished;
    gj["failed"] = g.runs - g.finished - g.forbidden;
    if (g.forbidden > 0) gj["forbidden"] = g.forbidden;
    gj["succeeded"] = g.succeeded;
    gj["success_rate"] =
        g.runs > g.forbidden
            ? Json(static_cast<double>(g.succeeded) / static_cast<double>(g.runs - g.forbidden))
            : Json();
    gj["stats"] = Json::object();
    for (size_t k = 0; k < quantities.size(); ++k) {
      const SweepStat& s = g.stats[k];
      Json sj;
      if (s.count == 0) {
        sj["mean"] = sj["std"] = sj["min"] = sj["max"] = nullptr;
      } else {
        sj["mean"] = s.mean;
        sj["std"] = s.stddev;
        sj["min"] = s.min;
        sj["max"] = s.max;
      }
      // JSON has no infinity: a percentile on a failed run is the string "inf".
      auto percentile = [&](double x) { return std::isfinite(x) ? Json(x) : Json("inf"); };
      if (s.ranked == 0) {
        sj["p05"] = sj["p50"] = sj["p95"] = nullptr;
      } else {
        sj["p05"] = percentile(s.p05);
        sj["p50"] = percentile(s.p50);
        sj["p95"] = percentile(s.p95);
      }
      gj["stats"][quantities[k].key] = std::move(sj);
    }
    gj["worst"] = g.has_worst ? worst_json(g.worst) : Json();
    j["groups"].push_back(std::move(gj));
  }
  const SweepGroup* w = WorstGroup(groups, result);
  j["worst"] = w ? worst_json(w->worst) : Json();
  j["failures"] = Json::array();
  for (size_t i = 0; i < runs.size(); ++i) {
    if (result.runs[i].finished() || result.runs[i].forbidden) continue;
    j["failures"].push_back({{"index", i}, {"message", result.runs[i].message}});
  }
  return j.dump(2) + "\n";
}

}  // namespace handy::io
