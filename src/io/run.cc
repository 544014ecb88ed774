#include "handy/io/run.h"

#include <fmt/format.h>
#include <unistd.h>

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

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  BuiltScenario b = BuildScenario(scenario);
  Simulator& sim = *b.simulator;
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
  r.samples.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  ProgressData pd{&options, sim.duration()};
  const auto start = std::chrono::steady_clock::now();
  r.status = sim.Run(&r.samples, options.progress || TestPauseSet("run") ? ProgressThunk : nullptr,
                     &pd, options.stop);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.finished()) r.message = sim.message();
  if (reconfiguring) r.reconfigurations = reconfiguring->reconfigurations();
  r.metrics = ComputeMetrics(r.samples, r.dt, scenario.simulation.metrics_from,
                             r.finished() ? LastSample::kFinalState : LastSample::kApplied);
  r.metrics.steps = sim.step_index();
  r.metrics.sim_time_s = sim.time();
  r.steps_per_second =
      r.wall_time_s > 0.0 ? static_cast<double>(r.metrics.steps) / r.wall_time_s : 0.0;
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
    for (const Reconfiguration& e : r.reconfigurations) made += e.t <= s.t ? 1 : 0;  // NaN: not
    row->push_back(made);
  }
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
  for (const Sample& s : r.samples) {
    TimeseriesRow(r, s, &row);
    auto out = std::back_inserter(buf);
    fmt::format_to(out, "{}", row[0]);
    for (size_t i = 1; i < row.size(); ++i) fmt::format_to(out, ",{}", row[i]);
    fmt::format_to(out, "\n");
    if (buf.size() > (1 << 20)) flush();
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
