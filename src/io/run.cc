#include "handy/io/run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "handy/common/error.h"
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

  r.samples.reserve(static_cast<size_t>(sim.num_steps()) + 1);
  ProgressData pd{&options, sim.duration()};
  const auto start = std::chrono::steady_clock::now();
  r.status = sim.Run(&r.samples, options.progress || TestPauseSet("run") ? ProgressThunk : nullptr,
                     &pd, options.stop);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.finished()) r.message = sim.message();
  r.metrics = ComputeMetrics(r.samples, r.dt, scenario.simulation.metrics_from);
  r.metrics.steps = sim.step_index();
  r.metrics.sim_time_s = sim.time();
  r.steps_per_second =
      r.wall_time_s > 0.0 ? static_cast<double>(r.metrics.steps) / r.wall_time_s : 0.0;
  return r;
}

std::string TimeseriesHeader(const std::vector<std::string>& names) {
  std::string h =
      "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,x_d,y_d,z_d,phi_d,theta_d,psi_d,"
      "e_x,e_y,e_z,e_phi,e_theta,e_psi,x_E,y_E,z_E,";
  for (const std::string& n : names) h += "F_" + n + ",";
  return h + "tau_X,tau_Y,tau_Z,tau_K,tau_M,tau_N,u_c,v_c,w_c,p_c,q_c,r_c,saturated";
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
  fmt::format_to(std::back_inserter(buf), "{}\n", TimeseriesHeader(r.thruster_names));
  for (const Sample& s : r.samples) {
    auto out = std::back_inserter(buf);
    fmt::format_to(out, "{}", s.t);
    for (int i = 0; i < 6; ++i) fmt::format_to(out, ",{}", s.eta(i));
    for (int i = 0; i < 6; ++i) fmt::format_to(out, ",{}", s.nu(i));
    for (int i = 0; i < 6; ++i) fmt::format_to(out, ",{}", s.ref.eta(i));
    for (int i = 0; i < 6; ++i) fmt::format_to(out, ",{}", s.error(i));
    for (int i = 0; i < 3; ++i) fmt::format_to(out, ",{}", s.eta_E(i));
    for (Eigen::Index k = 0; k < s.control.u.size(); ++k)
      fmt::format_to(out, ",{}", s.control.u(k));
    for (int i = 0; i < 6; ++i) fmt::format_to(out, ",{}", s.control.tau(i));
    for (int i = 0; i < 6; ++i) fmt::format_to(out, ",{}", s.control.nu_c(i));
    fmt::format_to(out, ",{}\n", s.control.saturated ? 1 : 0);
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
