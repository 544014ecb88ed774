#include "handy/io/run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "handy/common/error.h"
#include "handy/guidance/handy_matrix.h"
#include "handy/io/builder.h"
#include "handy/io/interrupt.h"
#include "handy/io/resolved_scenario.h"

#include "batch_common.h"

namespace handy::io {
namespace {

using detail::Normalized;
using detail::WriteText;

namespace fs = std::filesystem;

struct ProgressData {
  const RunOptions* options;
  double duration;
};

void ProgressThunk(double fraction, void* data) {
  const auto* d = static_cast<const ProgressData*>(data);
  TestPause("run");  // tests/app/signals_test.cc signals the run here
  if (d->options->progress) d->options->progress(fraction, fraction * d->duration);
}

}  // namespace

const char* StatusName(SimulationStatus status) noexcept {
  if (status == SimulationStatus::kInterrupted) return "interrupted";
  return status == SimulationStatus::kFinished ? "finished" : "failed";
}

namespace {

/// What a run's result says before it runs: names, columns, the resolved scenario.
RunResult Describe(const Scenario& scenario, const BuiltScenario& b, const RunOptions& options) {
  const Simulator& sim = *b.simulator;
  RunResult r;
  r.scenario = scenario.name;
  r.controller = ControllerKind(scenario.controller);
  r.solution = b.solution.name;
  r.solution_why = b.solution.why;
  r.dt = b.sim.dt;
  r.tracking_point = sim.tracking_point();
  for (const Thruster& t : b.model->params().thrusters) r.thruster_names.push_back(t.name);
  if (options.resolved_yaml) r.resolved_yaml = ResolvedScenarioYaml(scenario, b);

  r.logs_commands = sim.plant().forces_differ();
  r.logs_measured = sim.sensing();
  r.logs_quaternion = sim.plant().attitude() == PlantAttitude::kQuaternion;
  const auto* reconfiguring = dynamic_cast<const ReconfiguringController*>(b.controller.get());
  r.logs_reconfiguration = reconfiguring != nullptr;
  r.every = scenario.output.every;
  return r;
}

/// The values of one row, with the switches `plan` holds (t set for those made).
void AppendRow(const RunResult& r, const std::vector<Reconfiguration>& plan, const Sample& s,
               std::vector<double>* row) {
  row->clear();
  const auto put = [row](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) row->push_back(v(i));
  };
  row->push_back(s.t);
  put(s.eta);
  put(s.nu);
  put(s.ref.eta);
  put(s.error);
  put(s.eta_E.head<3>());
  put(s.force);
  if (r.logs_commands) put(s.control.u);
  put(s.control.tau);
  put(s.control.nu_c);
  row->push_back(s.control.saturated ? 1.0 : 0.0);
  if (r.logs_measured) {
    put(s.eta_measured);
    put(s.nu_measured);
  }
  if (r.logs_quaternion) put(s.quaternion);
  if (r.logs_reconfiguration) {  // the switches made by t (each at a control instant)
    int made = 0;
    for (const Reconfiguration& e : plan) made += e.t <= s.t ? 1 : 0;  // NaN: not made
    row->push_back(made);
  }
}

/// One CSV line of the row's values (shortest round-trip text of each double).
void FormatRow(const std::vector<double>& row, fmt::memory_buffer* buf) {
  auto out = std::back_inserter(*buf);
  fmt::format_to(out, "{}", row[0]);
  for (size_t i = 1; i < row.size(); ++i) fmt::format_to(out, ",{}", row[i]);
  fmt::format_to(out, "\n");
}

constexpr size_t kFlushBytes = 1 << 20;  // the CSV text is written in pieces of about 1 MiB

/// timeseries.csv written as the run goes (Simulator::Run's sink): the metrics of every
/// sample, the rows of samples 0, every, 2 every, ... and of the final state. Put never throws:
/// an I/O error is kept and Close reports it.
class TimeseriesWriter final : public SampleSink {
 public:
  TimeseriesWriter(const RunResult& r, const std::vector<Reconfiguration>* plan, long num_steps,
                   double from_s, const fs::path& file)
      : r_(r), plan_(plan), num_steps_(num_steps), file_(file), metrics_(r.dt, from_s) {
    f_ = std::fopen(file.c_str(), "wb");
    if (!f_) throw std::runtime_error("cannot write " + file.string());
    fmt::format_to(std::back_inserter(buf_), "{}\n", TimeseriesHeader(r));
    buf_.reserve(2 * kFlushBytes);
  }
  ~TimeseriesWriter() override {
    if (f_) std::fclose(f_);
  }
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  void Put(const Sample& s) noexcept override {
    metrics_.Add(s);  // every sample, whatever is written
    const long k = index_++;
    if (k % r_.every != 0 && k != num_steps_) return;  // t_N, the final state, always
    ++rows_;
    if (!ok_) return;
    try {  // the row's vector and the buffer allocate only while they grow to their size
      AppendRow(r_, plan_ ? *plan_ : r_.reconfigurations, s, &row_);
      FormatRow(row_, &buf_);
    } catch (...) {
      ok_ = false;
    }
    if (buf_.size() > kFlushBytes) Flush();
  }
  /// Writes what is buffered and closes the file; throws std::runtime_error on an I/O error.
  void Close() {
    Flush();
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (!ok_ || !closed) throw std::runtime_error("cannot write " + file_.string());
  }
  const MetricsAccumulator& metrics() const noexcept { return metrics_; }
  long rows() const noexcept { return rows_; }

 private:
  void Flush() noexcept {
    ok_ = ok_ && std::fwrite(buf_.data(), 1, buf_.size(), f_) == buf_.size();
    buf_.clear();
  }
  const RunResult& r_;
  const std::vector<Reconfiguration>* plan_;
  long num_steps_;
  fs::path file_;
  std::FILE* f_ = nullptr;
  fmt::memory_buffer buf_;
  std::vector<double> row_;
  MetricsAccumulator metrics_;
  long index_ = 0, rows_ = 0;
  bool ok_ = true;
};

/// The samples timeseries.csv gets, kept in memory (RunScenarioRows' sink): samples 0, every,
/// 2 every, ... and the last one made (t_N of a finished run); the metrics of every sample. Put
/// does not allocate: `rows` has room for TimeseriesRows(num_steps, every) samples.
class RowKeeper final : public SampleSink {
 public:
  RowKeeper(int every, double dt, double from_s, std::vector<Sample>* rows) noexcept
      : every_(every), rows_(rows), metrics_(dt, from_s) {}

  void Put(const Sample& s) noexcept override {
    metrics_.Add(s);  // every sample, whatever is kept
    if (index_++ % every_ == 0) {
      rows_->push_back(s);
      last_pending_ = false;
    } else {
      last_ = s;
      last_pending_ = true;
    }
  }
  /// Appends the last sample made when it is not already kept (a multiple of every).
  void Finish() {
    if (last_pending_) rows_->push_back(last_);
    last_pending_ = false;
  }
  const MetricsAccumulator& metrics() const noexcept { return metrics_; }

 private:
  long every_;
  std::vector<Sample>* rows_;
  MetricsAccumulator metrics_;
  Sample last_;
  long index_ = 0;
  bool last_pending_ = false;
};

/// The run's result once it ran: status, message, the switches, timings, steps.
void Conclude(const Simulator& sim, const Controller* controller, double wall_time_s,
              SimulationStatus status, RunResult* r) {
  r->status = status;
  r->wall_time_s = wall_time_s;
  if (!r->finished()) r->message = sim.message();
  if (const auto* c = dynamic_cast<const ReconfiguringController*>(controller))
    r->reconfigurations = c->reconfigurations();
}

/// The simulation into `sink` (a SampleSink, or the vector of every sample) with the options'
/// progress and stop, timed, then concluded into r: what every way of running a scenario does.
template <class Sink>
void RunAndConclude(Simulator& sim, const BuiltScenario& b, Sink&& sink, const RunOptions& options,
                    RunResult* r) {
  ProgressData pd{&options, sim.duration()};
  const auto start = std::chrono::steady_clock::now();
  const SimulationStatus status =
      sim.Run(std::forward<Sink>(sink),
              options.progress || TestPauseSet("run") ? ProgressThunk : nullptr, &pd, options.stop);
  Conclude(sim, b.controller.get(),
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), status,
           r);
}

void Finalize(const Simulator& sim, RunResult* r) {
  r->metrics.steps = sim.step_index();
  r->metrics.sim_time_s = sim.time();
  r->steps_per_second =
      r->wall_time_s > 0.0 ? static_cast<double>(r->metrics.steps) / r->wall_time_s : 0.0;
}

}  // namespace

long TimeseriesRows(long num_steps, int every) {
  // t_0, t_every, ..., the last multiple of every below N, then t_N: ceil(N / every) + 1.
  return (num_steps + every - 1) / every + 1;
}

void CheckRunSize(const Scenario& scenario, const BuiltScenario& b, bool samples_in_memory) {
  const long steps = b.simulator->num_steps();
  const long limit = scenario.output.max_samples;
  const YamlSource& source = *scenario.source;
  if (samples_in_memory) {  // compare: the run's every sample, in memory until it is written
    const long samples = steps + 1;
    if (samples <= limit) return;
    throw YamlReader::ErrorAtPath(
        source, "output.max_samples",
        fmt::format("the run would hold {} samples in memory ({} steps; about {:.1f} GB at {} "
                    "bytes a sample), more than the limit of {} samples; raise "
                    "output.max_samples, or run it alone with handy run, which writes its "
                    "samples as it goes (decimated with output.every)",
                    samples, steps, static_cast<double>(samples) * sizeof(Sample) / 1e9,
                    sizeof(Sample), limit));
  }
  const int every = scenario.output.every;
  const long rows = TimeseriesRows(steps, every);
  if (rows <= limit) return;
  RunOptions columns_only;  // the header's columns, without the resolved scenario
  columns_only.resolved_yaml = false;
  const RunResult r = Describe(scenario, b, columns_only);
  const std::string header = TimeseriesHeader(r);
  const long columns = std::count(header.begin(), header.end(), ',') + 1;
  throw YamlReader::ErrorAtPath(
      source, "output.max_samples",
      fmt::format("the run would write {} rows to timeseries.csv ({} steps, output.every {}; "
                  "up to {:.1f} GB: {} columns of up to 25 characters), more than the limit of {} "
                  "rows; raise output.max_samples, or write every N-th sample with output.every{}",
                  rows, steps, every, static_cast<double>(rows) * columns * 25 / 1e9, columns,
                  limit,
                  limit >= 2 ? fmt::format(" (every >= {} fits)", (steps + limit - 2) / (limit - 1))
                             : std::string()));
}

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  BuiltScenario b = BuildScenario(scenario);
  Simulator& sim = *b.simulator;
  RunResult r = Describe(scenario, b, options);
  r.samples.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  RunAndConclude(sim, b, &r.samples, options, &r);
  r.metrics = ComputeMetrics(r.samples, r.dt, scenario.simulation.metrics_from,
                             r.finished() ? LastSample::kFinalState : LastSample::kApplied);
  Finalize(sim, &r);
  return r;
}

RunResult RunScenarioRows(const Scenario& scenario, const RunOptions& options) {
  BuiltScenario b = BuildScenario(scenario);
  Simulator& sim = *b.simulator;
  CheckRunSize(scenario, b, /*samples_in_memory=*/false);  // the rows are what is held
  RunResult r = Describe(scenario, b, options);
  r.samples.reserve(static_cast<size_t>(TimeseriesRows(sim.num_steps(), r.every)));
  RowKeeper keeper(r.every, r.dt, scenario.simulation.metrics_from, &r.samples);
  RunAndConclude(sim, b, keeper, options, &r);
  keeper.Finish();
  r.metrics =
      keeper.metrics().Finish(r.finished() ? LastSample::kFinalState : LastSample::kApplied);
  Finalize(sim, &r);
  r.every = 1;  // the samples are the rows: WriteRunFolder writes each of them
  return r;
}

RunResult RunScenarioToFolder(const Scenario& scenario, const fs::path& dir, bool force,
                              const RunOptions& options) {
  BuiltScenario b = BuildScenario(scenario);
  Simulator& sim = *b.simulator;
  CheckRunSize(scenario, b, /*samples_in_memory=*/false);
  RunResult r = Describe(scenario, b, options);
  StagedFolder tmp(Normalized(dir), force);  // removed unless committed: a failure writes nothing
  const auto* reconfiguring = dynamic_cast<const ReconfiguringController*>(b.controller.get());
  TimeseriesWriter writer(r, reconfiguring ? &reconfiguring->reconfigurations() : nullptr,
                          sim.num_steps(), scenario.simulation.metrics_from,
                          tmp.path() / "timeseries.csv");
  RunAndConclude(sim, b, writer, options, &r);
  r.metrics =
      writer.metrics().Finish(r.finished() ? LastSample::kFinalState : LastSample::kApplied);
  Finalize(sim, &r);
  // Not finished, or a signal came after the last step: the staging folder goes with `tmp`.
  if (!r.finished() || (options.stop && options.stop->load())) return r;
  writer.Close();
  WriteText(tmp.path() / "metrics.json", MetricsJson(r));
  WriteText(tmp.path() / "scenario.yaml", r.resolved_yaml);
  tmp.Commit();
  return r;
}

std::string TimeseriesHeader(const RunResult& r) {
  std::string h =
      "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,x_d,y_d,z_d,phi_d,theta_d,psi_d,"
      "e_x,e_y,e_z,e_phi,e_theta,e_psi,x_E,y_E,z_E,";
  for (const std::string& n : r.thruster_names) h += "F_" + n + ",";
  if (r.logs_commands)
    for (const std::string& n : r.thruster_names) h += "F_cmd_" + n + ",";
  h += "tau_X,tau_Y,tau_Z,tau_K,tau_M,tau_N,u_c,v_c,w_c,p_c,q_c,r_c,saturated";
  if (r.logs_measured) {
    h += ",x_meas,y_meas,z_meas,phi_meas,theta_meas,psi_meas,u_meas,v_meas,w_meas,p_meas,"
         "q_meas,r_meas";
  }
  if (r.logs_quaternion) h += ",q_w,q_x,q_y,q_z";
  if (r.logs_reconfiguration) h += ",reconfiguration";
  return h;
}

void TimeseriesRow(const RunResult& r, const Sample& s, std::vector<double>* row) {
  AppendRow(r, r.reconfigurations, s, row);
}

void WriteTimeseriesCsv(const RunResult& r, const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + file.string());
  fmt::memory_buffer buf;
  bool ok = true;
  const auto flush = [&] {
    ok = ok && std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
    buf.clear();
  };
  fmt::format_to(std::back_inserter(buf), "{}\n", TimeseriesHeader(r));
  std::vector<double> row;
  const size_t n = r.samples.size();
  for (size_t k = 0; k < n; ++k) {  // every-th sample, and the last (a finished run's t_N)
    if (k % static_cast<size_t>(r.every) != 0 && k + 1 != n) continue;
    TimeseriesRow(r, r.samples[k], &row);
    FormatRow(row, &buf);
    if (buf.size() > kFlushBytes) flush();
  }
  flush();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) throw std::runtime_error("cannot write " + file.string());
}

std::string MetricsJson(const RunResult& r) {
  const Metrics& m = r.metrics;
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["solution"] = r.solution;
  j["solution_choice"] = r.solution_why;  // non-empty for solution: auto
  j["status"] = StatusName(r.status);
  j["message"] = r.message;
  j["steps"] = m.steps;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["metrics_from_s"] = m.from_s;
  j["steps_per_second"] = r.steps_per_second;
  for (const MetricField& f : kMetricFields) j[std::string(f.key)] = f.Value(m);
  if (r.logs_reconfiguration) {  // the switches made (a run that ended before one: not listed)
    const auto configuration = [](const ControllerConfiguration& c) {
      nlohmann::ordered_json x;
      x["task"] = DofListString(c.task);
      x["solution"] = SolutionName(c.freed);
      x["exact_H"] = c.exact_H;
      return x;
    };
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Reconfiguration& e : r.reconfigurations) {
      if (std::isnan(e.t)) continue;
      nlohmann::ordered_json x;
      x["t"] = e.t;
      std::vector<std::string> failed;
      for (int k : e.failed) failed.push_back(r.thruster_names[static_cast<size_t>(k)]);
      x["failed"] = failed;
      x["fault_at"] = e.fault_at;
      x["from"] = configuration(e.from);
      x["to"] = configuration(e.to);
      x["reduced_task"] = e.reduced;
      nlohmann::ordered_json candidates = nlohmann::ordered_json::array();
      for (const ControllerConfiguration& c : e.candidates) candidates.push_back(configuration(c));
      x["candidates"] = candidates;
      x["reason"] = e.reason;
      list.push_back(x);
    }
    j["reconfigurations"] = list;
  }
  return j.dump(2) + "\n";
}

void WriteRunFolder(const RunResult& r, const fs::path& dir_in, bool force) {
  StagedFolder tmp(Normalized(dir_in), force);  // checks the folder (CheckOutputFolder)
  WriteTimeseriesCsv(r, tmp.path() / "timeseries.csv");
  WriteText(tmp.path() / "metrics.json", MetricsJson(r));
  WriteText(tmp.path() / "scenario.yaml", r.resolved_yaml);
  tmp.Commit();
}

}  // namespace handy::io
