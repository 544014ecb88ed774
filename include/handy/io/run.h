// Running a scenario and writing its run folder, as one library call each, so that every
// command (handy run, handy compare, ...) does "load with overrides -> build -> run -> write".
//
//   Scenario s = LoadScenario("scenarios/paper-hp.yaml", {"trajectory.speed=0.3"});
//   CheckOutputFolder("out/paper-hp", force);      // refuse early, before a long run
//   RunResult r = RunScenario(s, {});              // throws InputError on bad input
//   if (!r.finished()) { /* r.message: "t = 12.340 s: w is nan" */ }
//   WriteRunFolder(r, "out/paper-hp", force);      // timeseries.csv, metrics.json, scenario.yaml
//
// handy run itself streams instead (constant memory, output.every, output.max_samples):
//   RunResult r = RunScenarioToFolder(s, "out/paper-hp", force);  // written when r.finished()
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "handy/control/reconfiguring_controller.h"
#include "handy/io/output_folder.h"  // CheckOutputFolder
#include "handy/io/scenario.h"
#include "handy/sim/metrics.h"
#include "handy/sim/simulator.h"

namespace handy::io {

struct BuiltScenario;  // handy/io/builder.h

struct RunOptions {
  /// Called about every 1% of the run with the fraction done and the simulated time [s];
  /// may be empty.
  std::function<void(double fraction, double t)> progress;
  /// Fill RunResult::resolved_yaml (what scenario.yaml holds). A sweep, which writes no run
  /// folders, turns it off: emitting the vehicle and scenario as YAML is a large part of a
  /// short run's cost.
  bool resolved_yaml = true;
  /// When set (a signal, handy/io/interrupt.h), the run stops at the next step boundary with
  /// status kInterrupted; may be null.
  const std::atomic<bool>* stop = nullptr;
};

struct RunResult {
  std::string scenario;      ///< scenario name
  std::string controller;    ///< controller kind
  std::string solution;      ///< the solution run (ResolveSolution: "auto" resolved)
  std::string solution_why;  ///< for solution "auto": what was picked and why; else empty
  SimulationStatus status = SimulationStatus::kRunning;
  std::string message;  ///< the simulator's message when the run failed, else empty
  double dt = 0.0;      ///< [s]
  Vector3 tracking_point = Vector3::Zero();  ///< [m] E (body frame), for x_E, y_E, z_E
  std::vector<std::string> thruster_names;
  /// The thrusters' forces differ from their commands (a response or a fault): the timeseries
  /// has F_cmd_<name> columns beside F_<name>.
  bool logs_commands = false;
  /// The controller was not given the true state (noise or delay): the timeseries has the
  /// measured eta and nu columns.
  bool logs_measured = false;
  /// The plant integrates a quaternion (simulation.attitude: quaternion): the timeseries has
  /// q_w, q_x, q_y, q_z at the end.
  bool logs_quaternion = false;
  /// The controller reconfigures after failures (controller.reconfiguration): the timeseries has
  /// the `reconfiguration` column, metrics.json the switches.
  bool logs_reconfiguration = false;
  std::vector<Reconfiguration> reconfigurations;  ///< planned switches; t set for those made
  /// timeseries.csv holds samples 0, every, 2 every, ... and the last (output.every).
  int every = 1;
  std::vector<Sample> samples;  ///< t_0 .. t_N (a failed run: up to the failing step); empty
                                ///< after RunScenarioToFolder, which keeps none; the rows of
                                ///< timeseries.csv only after RunScenarioRows
  Metrics metrics;              ///< steps and sim_time_s are the simulator's
  double wall_time_s = 0.0;     ///< [s] simulation only
  double steps_per_second = 0.0;
  std::string resolved_yaml;  ///< ResolvedScenarioYaml of the scenario run

  bool finished() const noexcept { return status == SimulationStatus::kFinished; }
};

/// Builds and runs the scenario. Bad input throws InputError; numerical trouble is not an
/// exception: the result's status is not kFinished and message says when and what.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

/// handy run's way: builds the scenario, refuses a run whose timeseries.csv would have more than
/// output.max_samples rows (CheckRunSize) before it starts, then runs it with its timeseries
/// written as it goes into the staging folder of `dir` (rows of samples 0, every, 2 every, ...
/// and of the final state; the metrics of every sample), in memory that does not grow with the
/// run. A finished run's folder is committed (metrics.json, scenario.yaml, the marker); a failed
/// or interrupted one leaves nothing (the staging folder is removed) and its result says why.
/// The result holds no samples. Throws InputError (bad input, refusal) or std::runtime_error
/// (I/O).
RunResult RunScenarioToFolder(const Scenario& scenario, const std::filesystem::path& dir,
                              bool force, const RunOptions& options = {});

/// handy run's rows kept in memory instead of written (the Python module's run and run_scenario):
/// refuses as RunScenarioToFolder does (CheckRunSize: more rows than output.max_samples) before it
/// runs, then runs with `samples` holding only the samples handy run writes (t_0, t_every,
/// t_2every, ... and the last one, t_N of a finished run; a failed run's last sample), in memory
/// that grows with the rows, and the metrics of every sample (RunScenario's, whatever
/// output.every is). `every` is 1 in the result: its samples are the rows, so WriteRunFolder
/// writes handy run's timeseries.csv byte for byte. Throws InputError like RunScenario.
RunResult RunScenarioRows(const Scenario& scenario, const RunOptions& options = {});

/// The rows of timeseries.csv of a run of `num_steps` steps written every `every`-th sample:
/// t_0, t_every, ... and t_N, ceil(num_steps / every) + 1.
long TimeseriesRows(long num_steps, int every);

/// Refuses (InputError at output.max_samples, naming the file or the --set) a run whose output
/// exceeds output.max_samples, before it starts: TimeseriesRows of its steps and output.every
/// (with the size on disk it would take), or with `samples_in_memory` (compare, which keeps a
/// run's samples until its folder is written) its steps + 1 samples (with the memory they take).
void CheckRunSize(const Scenario& scenario, const BuiltScenario& built, bool samples_in_memory);

/// Writes timeseries.csv, metrics.json, scenario.yaml and the marker into a staging folder
/// beside dir and renames it to dir at the end (StagedFolder, output_folder.h): an existing
/// non-empty dir is refused without force, and with force replaced only when handy wrote it
/// and only once the new folder is complete. On any error nothing is left behind (the old dir
/// stays). Throws InputError (refusal) or std::runtime_error (I/O).
void WriteRunFolder(const RunResult& result, const std::filesystem::path& dir, bool force);

/// The exact timeseries.csv header of a run (no newline): the columns of every run, F_cmd_<name>
/// after the F_<name> when logs_commands, the measured state x_meas..r_meas when logs_measured,
/// then the plant's quaternion q_w..q_z when logs_quaternion, and `reconfiguration` (the switches
/// made so far) last when logs_reconfiguration.
std::string TimeseriesHeader(const RunResult& result);
/// The values of one row of the timeseries, in the header's order (saturated as 0 or 1).
void TimeseriesRow(const RunResult& result, const Sample& sample, std::vector<double>* row);
/// Writes the timeseries (header + one row per sample, or every `result.every`-th and the last);
/// throws std::runtime_error on I/O.
void WriteTimeseriesCsv(const RunResult& result, const std::filesystem::path& file);
/// metrics.json text (keys in the order of the shared brief).
std::string MetricsJson(const RunResult& result);

/// "finished", "interrupted" or "failed".
const char* StatusName(SimulationStatus status) noexcept;

}  // namespace handy::io
