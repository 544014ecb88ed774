// handy sweep: run many variants of one scenario (a grid of parameter values and/or Monte
// Carlo draws), write the table of their metrics (runs.csv), the statistics per grid point
// (summary.md, summary.json), the resolved sweep (sweep.yaml) and the figure. The logic is in
// src/io/sweep.cc; this file translates options, prints progress and calls the plotting
// script (app/command.h).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "handy/common/error.h"
#include "handy/io/interrupt.h"
#include "handy/io/output_folder.h"
#include "handy/io/sweep.h"
#include "handy/io/sweep_report.h"
#include "handy/io/yaml_reader.h"
#include "sweep_mpi.h"
#include "sweep_progress.h"

namespace handy::cli {
namespace {

namespace fs = std::filesystem;

struct SweepCommandOptions {
  std::string sweep;
  std::string out;
  std::string resume;  ///< --resume DIR: complete that folder
  std::string shard;   ///< --shard i/N
  std::vector<std::string> overrides;
  bool force = false;
  int jobs = 2;
  CLI::Option* jobs_option = nullptr;  ///< given or not (the default is 1 per rank under MPI)
  bool no_plots = false;
  bool quiet = false;
};

void PrintSummary(const io::Sweep& sweep, const std::vector<io::SweepRun>& runs,
                  const io::SweepResult& r) {
  const size_t finished = r.Finished();
  std::printf("sweep %s: %zu runs, %zu finished, %zu failed in %s with %d job%s (%.2f runs/s)\n",
              sweep.name.c_str(), r.runs.size(), finished, r.runs.size() - finished,
              Duration(r.wall_time_s).c_str(), r.jobs, r.jobs == 1 ? "" : "s",
              r.wall_time_s > 0.0 ? static_cast<double>(r.runs.size()) / r.wall_time_s : 0.0);
  const std::vector<io::SweepGroup> groups = io::SummarizeSweep(sweep, runs, r);
  const size_t xyz = io::SweepQuantityIndex("max_abs_e_xyz_mm");
  const size_t thrust = io::SweepQuantityIndex("max_thruster_force_N");
  if (groups.size() > 1 && groups.size() <= 20) {
    std::printf("  %-48s %5s %9s %9s %9s %9s\n", "group", "ok", "mean [mm]", "max [mm]", "mean [N]",
                "max [N]");
    for (const io::SweepGroup& g : groups) {
      if (g.finished == 0) {
        std::printf("  %-48s %2zu/%-2zu\n", g.label.c_str(), g.finished, g.runs);
        continue;
      }
      std::printf("  %-48s %2zu/%-2zu %9.2f %9.2f %9.2f %9.2f\n", g.label.c_str(), g.finished,
                  g.runs, g.stats[xyz].mean, g.stats[xyz].max, g.stats[thrust].mean,
                  g.stats[thrust].max);
    }
  }
  const io::SweepGroup* worst = nullptr;
  for (const io::SweepGroup& g : groups)
    if (g.has_worst && (!worst || g.stats[xyz].max > worst->stats[xyz].max)) worst = &g;
  if (worst) {
    std::printf("  worst run %zu (%s): peak position error of E %.2f mm\n    %s\n", worst->worst,
                worst->label.c_str(), worst->stats[xyz].max,
                io::ReproduceCommand(sweep, runs[worst->worst]).c_str());
  }
  for (size_t i = 0, shown = 0; i < r.runs.size() && shown < 5; ++i) {
    if (r.runs[i].finished()) continue;
    std::printf("  run %zu failed: %s\n", i, r.runs[i].message.c_str());
    ++shown;
  }
}

/// Threads per process: --jobs, or its default: 2, or 1 per rank under mpirun (also for the
/// one process of `mpirun -n 1` when mpirun bound it to one CPU, as it does by default).
int Jobs(const SweepCommandOptions& o, const MpiWorld& world) {
  const bool given = o.jobs_option && o.jobs_option->count() > 0;
  if (given) return o.jobs;
  if (world.size > 1 || (LaunchedByMpirun() && AllowedCpus() == 1)) return 1;
  return 2;
}

/// Under mpirun, more threads than this rank's CPUs share them: rank 0 says so (the other
/// ranks print nothing; they are laid out alike).
void WarnIfOversubscribed(int jobs) {
  const int cpus = AllowedCpus();
  if (!LaunchedByMpirun() || cpus <= 0 || jobs <= cpus) return;
  std::fprintf(stderr,
               "handy: warning: --jobs %d threads on the %d CPU%s this rank may use (OpenMPI's "
               "mpirun binds one or two ranks to a core each by default): they share %s; "
               "mpirun --map-by slot:PE=%d gives each rank %d cores, or run more ranks with "
               "--jobs 1\n",
               jobs, cpus, cpus == 1 ? "" : "s", cpus == 1 ? "it" : "them", jobs, jobs);
}

/// A rank other than 0 under mpirun: reads the sweep (rank 0 checks it), waits for rank 0 to
/// say it goes ahead, then runs what rank 0 hands out. Prints nothing: rank 0 does.
int RunSweepWorker(const SweepCommandOptions& o, MpiSession& mpi) {
  io::InstallStopHandlers();  // mpirun passes SIGINT / SIGTERM on to every rank
  std::optional<io::Sweep> sweep;
  std::vector<io::SweepRun> runs;
  std::string problem;
  try {
    sweep = io::LoadSweep(o.sweep, o.overrides);
    runs = io::ExpandSweep(*sweep);
  } catch (const std::exception& e) {
    problem = e.what();
  }
  const int code = mpi.AwaitAnnouncement();
  if (code == kMpiNothingToRun) return kExitOk;
  if (code != 0) return code;  // rank 0 said why
  if (!problem.empty()) {
    PrintError(fmt::format("MPI rank {}: {}", mpi.world().rank, problem));
    mpi.Abort(kExitFailure);
  }
  io::SweepOptions options;
  options.jobs = Jobs(o, mpi.world());
  options.stop = io::StopFlag();
  const io::YamlFileCache files;  // as RunSweep: the runs' base and vehicle files parsed once
  mpi.Work(*sweep, runs, options);
  return kExitOk;
}

int RunSweepOnRankZero(const SweepCommandOptions& o, MpiSession& mpi) {
  if (o.jobs < 1) {
    PrintError("--jobs: expected an integer >= 1, got " + std::to_string(o.jobs));
    return kExitBadInput;
  }
  // Everything is checked before anything runs or is written.
  const io::SweepShard shard = o.shard.empty() ? io::SweepShard{} : io::ParseSweepShard(o.shard);
  const io::Sweep sweep = io::LoadSweep(o.sweep, o.overrides);
  const std::vector<io::SweepRun> runs = io::ExpandSweep(sweep);
  io::ValidateSweep(sweep, runs);
  const fs::path out = !o.resume.empty() ? fs::path(o.resume)
                       : !o.out.empty()  ? fs::path(o.out)
                       : shard.Whole()
                           ? fs::path("out") / sweep.name
                           : fs::path("out") / fmt::format("{}.shard-{}-of-{}", sweep.name,
                                                           shard.index, shard.count);

  io::SweepOptions options;
  options.jobs = Jobs(o, mpi.world());
  WarnIfOversubscribed(options.jobs);
  options.force = o.force;
  options.resume = !o.resume.empty();
  options.shard = shard;
  SweepProgress progress(sweep.name);
  if (!o.quiet) {
    options.progress = [&progress](size_t done, size_t total, size_t failed, double elapsed) {
      progress.Update(done, total, failed, elapsed);
    };
  }
  io::InstallStopHandlers();  // SIGINT, SIGTERM: keep the finished runs, stop the others
  options.stop = io::StopFlag();
  if (mpi.world().size > 1) {
    // The runs go to every rank; rank 0 (this one) writes the rows as they come back.
    options.executor = [&](const std::vector<size_t>& todo, const io::SweepRunEnded& ended) {
      return mpi.Execute(sweep, runs, options, todo, ended);
    };
  }
  const io::SweepResult result = io::RunSweep(sweep, runs, out, options);
  if (result.already_complete) {
    std::printf("sweep %s: %s is complete (%zu runs); nothing to run\n", sweep.name.c_str(),
                out.c_str(), result.runs.size());
    return kExitOk;
  }
  if (options.resume && !o.quiet) {
    std::printf("sweep %s: resumed %s: %zu of %zu runs were done, %zu run now\n",
                sweep.name.c_str(), out.c_str(), result.resumed, runs.size(),
                runs.size() - result.resumed);
  }
  if (result.interrupted) {
    PrintError(
        fmt::format("sweep {} interrupted by {}: {} keeps the {} of {} runs that had "
                    "ended (runs.csv; marked interrupted in {})",
                    sweep.name, io::SignalName(io::StopSignal()), out.string(), result.kept,
                    runs.size(), io::kOutputMarker));
    return 128 + io::StopSignal();
  }

  if (!shard.Whole()) {
    const size_t n = shard.Runs(runs.size()), finished = result.Finished();
    if (!o.quiet) {
      std::printf(
          "sweep %s shard %zu/%zu: %zu runs, %zu finished, %zu failed in %s with %d job%s\n",
          sweep.name.c_str(), shard.index, shard.count, n, finished, n - finished,
          Duration(result.wall_time_s).c_str(), result.jobs, result.jobs == 1 ? "" : "s");
    }
    std::printf("shard: %s (runs.csv); once the %zu shards are complete: handy merge DIR...\n",
                out.c_str(), shard.count);
    return kExitOk;
  }
  if (!o.quiet) PrintSummary(sweep, runs, result);
  return PrintSweepOutputs(out, o.no_plots);
}

int RunSweepCommand(const SweepCommandOptions& o) {
  if (LaunchedProcesses() > 1 && !HaveMpi()) {
    PrintError(fmt::format(
        "started by mpirun as {} processes, but this handy was built without MPI (Debian: "
        "libopenmpi-dev, which scripts/setup.sh installs): each would run the whole sweep; "
        "rebuild, or run one process (threads: --jobs; job arrays: --shard)",
        LaunchedProcesses()));
    return kExitBadInput;
  }
  MpiSession mpi;  // MPI_Init only under mpirun with more than one process
  if (mpi.world().rank > 0) return RunSweepWorker(o, mpi);
  try {
    const int code = RunSweepOnRankZero(o, mpi);
    mpi.Announce(code == kExitOk ? kMpiNothingToRun : code);  // if the runs never started
    return code;
  } catch (const io::InputError&) {
    mpi.Announce(kExitBadInput);
    throw;
  } catch (const ConfigError&) {
    mpi.Announce(kExitBadInput);
    throw;
  } catch (...) {
    mpi.Announce(kExitFailure);
    throw;
  }
}

}  // namespace

void RegisterSweepCommand(CommandSet& commands) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = commands.Add(
      "sweep",
      "Run many variants of one scenario (a grid of values and/or Monte Carlo draws, from a "
      "sweep file) and write the table of their metrics (runs.csv), the statistics per grid "
      "point (summary.md, summary.json) and a figure; no per-run timeseries.",
      [o] { return RunSweepCommand(*o); });
  cmd->add_option("sweep", o->sweep, "sweep file (studies/sweep-*.yaml), or a shipped name")
      ->required()
      ->transform(DataFile("studies"));
  cmd->add_option("--out,-o", o->out, "output folder (default out/<sweep name>)")
      ->check(NonEmpty("a folder path"));
  cmd->add_option("--shard", o->shard,
                  "run shard i of N, the runs whose index is i modulo N (0 <= i < N), into "
                  "out/<sweep name>.shard-i-of-N unless --out; handy merge joins the shards");
  cmd->add_option("--set", o->overrides,
                  "override a scenario key in every run, KEY=VALUE with VALUE in YAML "
                  "(repeatable; applied last, after the grid and the draws)")
      ->allow_extra_args(false);
  CLI::Option* force = cmd->add_flag(
      "--force,-f", o->force,
      "replace an output folder that handy wrote (moved aside, removed once all runs are done)");
  cmd->add_option("--resume", o->resume,
                  "complete the folder DIR of an interrupted or killed run of the same sweep: "
                  "only the runs without a row in DIR/runs.csv run")
      ->check(NonEmpty("a folder path"))
      ->excludes(force)
      ->excludes("--out");
  o->jobs_option = cmd->add_option(
      "--jobs,-j", o->jobs,
      "runs simulated at the same time (threads), default 2; under mpirun, per rank, default 1");
  cmd->add_flag("--no-plots", o->no_plots, "do not call scripts/plot_sweep.py");
  cmd->add_flag("--quiet,-q", o->quiet, "print no progress and no summary (paths and errors only)");
  cmd->footer(
      "Example:\n"
      "  handy sweep studies/sweep-hr-speed-current.yaml --out out/sweep --force --jobs 2\n"
      "  handy sweep studies/sweep-hr-speed-current.yaml --resume out/sweep   # after a kill\n"
      "A run that fails numerically is a row with status failed in runs.csv, not an error.\n"
      "Each run's row is on disk as soon as it ends: a killed sweep loses only the runs in "
      "flight, and --resume runs them.\n"
      "Exit codes: 0 done, 1 I/O error or the figure failed (the tables are written), 2 bad "
      "input (nothing run or written), 130 / 143 interrupted by SIGINT / SIGTERM (the runs that "
      "had ended are kept).");
}

}  // namespace handy::cli
