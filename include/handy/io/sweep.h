// Sweep files (studies/sweep-*.yaml) and `handy sweep`: many variants of one scenario,
// a cartesian grid of parameter values and/or Monte Carlo draws, run in parallel; the result
// is a table of the runs' metrics (runs.csv) and statistics per grid point (summary.md,
// summary.json), without per-run timeseries. The format is documented in
// docs/configuration.md ("Sweep files").
//
//   Sweep sweep = LoadSweep("studies/sweep-hr-speed-current.yaml", {"simulation.dt=0.02"});
//   std::vector<SweepRun> runs = ExpandSweep(sweep);   // overrides and values of every run
//   ValidateSweep(sweep, runs);                        // bad keys/values before anything runs
//   SweepResult r = RunSweep(sweep, runs, "out/sweep", {.jobs = 2, .force = true});
//
// Run i is LoadScenario(base, runs[i].overrides) followed by RunScenario; its overrides are,
// in order: name=<sweep name>-<i>, the sweep's `set`, the grid point's values, the Monte
// Carlo draws, the command line's --set. Draws come from std::mt19937_64 seeded with the
// sweep's seed and the run index only, so a run's values depend neither on --jobs nor on the
// other runs, and every value is written in the shortest text that reads back to the same
// double (YamlNumber): the `overrides` column of runs.csv reproduces the run bit for bit.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "handy/io/run.h"
#include "handy/io/run_override.h"

namespace handy::io {

/// Largest number of runs a sweep may expand to (grid points times samples): 10^6, the
/// campaigns of 10^4 to 10^6 missions that MPI and shards are for. The limit is memory: every
/// process of a sweep (each MPI rank, each shard) holds the expanded runs, about 1.6 KB a run
/// with their outcomes (measured on the shipped sweep: 1,559 bytes a run at 10^5 runs), so
/// 1.6 GB at the cap. (It was 100,000 while one machine ran every run.)
inline constexpr size_t kMaxSweepRuns = 1000000;

/// One `grid:` key and its values.
struct SweepGridAxis {
  std::string key;                  ///< dotted scenario key, as for --set
  std::vector<std::string> values;  ///< each value as one-line YAML (the override's VALUE)
  /// runs.csv columns of this key: the key, or KEY[j] when every value is a list of numbers
  /// of the same length.
  std::vector<std::string> columns;
  /// cells[v][c]: the text of column c for value v.
  std::vector<std::vector<std::string>> cells;
  /// The axis of monte_carlo.levels (key "level", always last): it sets no scenario key, it
  /// scales the draws (SweepMonteCarlo::levels).
  bool is_level = false;
};

/// One `monte_carlo.uniform:` key: each component drawn uniformly in [low, high].
struct SweepUniform {
  std::string key;
  std::vector<double> low, high;  ///< one entry for a scalar key, n for a vector key
  bool is_list = false;           ///< the bounds were lists: the draw is written as a list
  /// runs.csv columns: the key, or KEY[j] for each component of a list.
  std::vector<std::string> Columns() const;
};

/// One `monte_carlo.centre:` entry (with levels only): the value a key takes at level 0.
struct SweepCentre {
  std::string key;             ///< a monte_carlo.uniform key
  std::vector<double> values;  ///< one per component of the key's draw
};

struct SweepMonteCarlo {
  size_t samples = 0;  ///< draws per grid point; 0: no Monte Carlo
  uint64_t seed = 1;
  std::vector<SweepUniform> uniform;
  /// Error levels l (>= 0, distinct; empty: none). With levels, the sweep has one more grid
  /// axis, "level", after the grid's keys, and the value a uniform key takes at level l is
  /// centre + l x, x drawn uniformly in [low, high] and centre from `centre` (0 by default):
  /// at level l, a factor with centre 1 and bounds [-1, 1] lies in [1 - l, 1 + l].
  std::vector<double> levels;
  std::vector<SweepCentre> centre;  ///< in file order; keys without an entry have centre 0
  /// Common random numbers: sample s of every grid point (and level) draws the same x, from
  /// std::seed_seq{seed, s} instead of {seed, index}, so that grid points differ only by
  /// their values and levels only by l.
  bool common_draws = false;
  size_t Components() const;  ///< numbers drawn per run
  /// The centre of component j of uniform key u (0 without a `centre` entry).
  double Centre(size_t u, size_t j) const;
};

struct Sweep {
  std::string name;
  std::string description;
  std::string file;                 ///< the sweep file as the user gave it
  std::string base;                 ///< the base scenario file, resolved against the sweep file
  std::vector<std::string> set;     ///< KEY=VALUE of the sweep's `set:`, in file order
  std::vector<SweepGridAxis> grid;  ///< in file order; the last key varies fastest
  SweepMonteCarlo monte_carlo;
  std::vector<std::string> cli_overrides;  ///< --set of the command line, applied last
  /// [m] A run succeeds when it finished and its peak position error of E (the largest of
  /// the x, y and z peaks, from simulation.metrics_from on) is at most this; +inf: when it
  /// finished (`success_max_error`, SweepGroup::succeeded).
  double success_max_error = std::numeric_limits<double>::infinity();

  size_t GridPoints() const;       ///< product of the grid's value counts (1 without a grid)
  size_t SamplesPerPoint() const;  ///< monte_carlo.samples (1 without Monte Carlo)
  size_t RunCount() const { return GridPoints() * SamplesPerPoint(); }
};

/// One run of the sweep: index = point * SamplesPerPoint() + sample.
struct SweepRun {
  size_t index = 0;
  size_t point = 0;                 ///< grid point (0 without a grid)
  size_t sample = 0;                ///< Monte Carlo sample within the point
  std::vector<size_t> grid_choice;  ///< the value index of each grid axis (the level's last)
  double level = 1.0;               ///< the error level l (1 without monte_carlo.levels)
  /// The Monte Carlo values applied, keys in file order, flattened: the draws x, or with
  /// levels centre + l x.
  std::vector<double> draws;
  /// The overrides in the order they apply, each with its origin: "name" (first), "set",
  /// "grid.KEY", "monte_carlo.uniform.KEY", "--set" (last).
  std::vector<RunOverride> overrides;
  /// The overrides that reproduce the run after `handy run BASE` (all but the name).
  std::vector<std::string> ReproducingOverrides() const { return ReproducingTexts(overrides); }
};

/// Reads a sweep file strictly (unknown keys, empty or duplicate grid values, low > high,
/// bounds of different lengths, neither grid nor monte_carlo, more than kMaxSweepRuns runs are
/// errors). Throws InputError naming the sweep file and the key.
Sweep LoadSweep(const std::string& path, const std::vector<std::string>& cli_overrides = {});

/// The Monte Carlo numbers of run `index` (empty without Monte Carlo): a std::mt19937_64
/// seeded with std::seed_seq{seed, index} (32-bit halves), then for each uniform key in file
/// order and each component std::uniform_real_distribution<double>(low, high). These are the
/// draws x before any level (ExpandSweep applies centre + l x); with common_draws, pass the
/// sample instead of the index.
std::vector<double> SweepDraws(const SweepMonteCarlo& monte_carlo, size_t index);

/// Every run of the sweep, in index order: grid points in the cartesian product's order (the
/// last grid key fastest), each with its samples.
std::vector<SweepRun> ExpandSweep(const Sweep& sweep);

/// Loads and builds the first run of every grid point, and the first grid point with every
/// Monte Carlo key at its low and at its high bound, so that bad keys and values are found
/// before anything runs. Throws InputError "SWEEP: grid.KEY: ..." (or monte_carlo.uniform.KEY,
/// set.KEY, base; "--set KEY" for the command line's overrides). With `allow_forbidden`, a grid
/// point whose tracking point E breaks a design rule (IsForbiddenTrackingPoint, paper section
/// 4.3 rule 1) is accepted: RunSweep with SweepOptions::report_forbidden reports it.
void ValidateSweep(const Sweep& sweep, const std::vector<SweepRun>& runs,
                   bool allow_forbidden = false);

/// A part of a sweep for a job array (`--shard i/N`): the runs whose index is i modulo N, so
/// that each shard gets runs of every grid point (docs/configuration.md, "Shards and job
/// arrays"). The default, 0/1, is the whole sweep.
struct SweepShard {
  size_t index = 0;  ///< i, 0 <= i < count
  size_t count = 1;  ///< N >= 1
  bool Contains(size_t run) const noexcept { return run % count == index; }
  bool Whole() const noexcept { return count == 1; }
  /// The runs of a sweep of `total` runs that fall in this shard.
  size_t Runs(size_t total) const noexcept {
    return total / count + (index < total % count ? 1 : 0);
  }
};

/// "i/N" (two integers, 0 <= i < N) as a SweepShard. Throws InputError at --shard naming what
/// was expected and the text found ("3/2", "0/0", "x").
SweepShard ParseSweepShard(const std::string& text);

struct SweepRunOutcome;
/// What RunSweep's runner calls as each run ends (its index, its outcome): false when no more
/// runs should start (a stop, a failed write).
using SweepRunEnded = std::function<bool(size_t index, SweepRunOutcome&& outcome)>;

struct SweepOptions {
  int jobs = 2;        ///< runs simulated at the same time (threads), >= 1
  bool force = false;  ///< replace an existing non-empty output folder
  /// A run whose E breaks a design rule (IsForbiddenTrackingPoint) is a row with status
  /// forbidden, not simulated (the tracking-point study); otherwise it is a failed row.
  bool report_forbidden = false;
  /// Called after each run (from any thread, serialised) with the runs done, the total, the
  /// failed ones among those done (not finished: failed or forbidden) and the time since the
  /// start [s], counting the runs of this call only (not those a resume read back); may be
  /// empty.
  std::function<void(size_t done, size_t total, size_t failed, double elapsed_s)> progress;
  /// When set (a signal, handy/io/interrupt.h), no new run starts and the running ones stop at
  /// their next step; RunSweep then keeps the finished runs (SweepResult::interrupted). May be
  /// null.
  const std::atomic<bool>* stop = nullptr;
  /// Complete the sweep folder out_dir instead of writing a new one: its rows are read back
  /// (a damaged last line is cut off and its run redone) and only the runs without a row
  /// run (docs/configuration.md, "Resuming a sweep"). out_dir must hold this sweep (its
  /// sweep.yaml); force is then not used.
  bool resume = false;
  /// Run only this shard's runs (--shard i/N); out_dir then holds the shard's rows, sweep.yaml
  /// of the whole sweep and a summary.md naming the shard, no statistics: `handy merge` joins
  /// the shards (handy/io/sweep_merge.h).
  SweepShard shard;
  /// Runs the runs elsewhere instead of `jobs` threads of this process (the MPI ranks of
  /// app/mpi/sweep_mpi.cc): called once with the indices to run (increasing); it calls `ended`
  /// once for each run that ended, finished or failed (never for one a stop interrupted), from
  /// any thread, and returns the number of threads that ran them. Empty: this process.
  std::function<int(const std::vector<size_t>& todo, const SweepRunEnded& ended)> executor;
};

/// What became of one run (no samples: a sweep's run keeps none, its metrics are accumulated
/// as it runs).
struct SweepRunOutcome {
  bool simulated = false;  ///< false: the run could not start (message says why)
  bool forbidden = false;  ///< not simulated: E breaks a design rule (report_forbidden)
  SimulationStatus status = SimulationStatus::kRunning;
  std::string message;       ///< the simulator's message (or the exception) when it failed
  std::string solution;      ///< the solution run (auto resolved); empty for other controllers
  Metrics metrics;           ///< up to the failing step for a failed run
  double wall_time_s = 0.0;  ///< [s] simulation only
  double steps_per_second = 0.0;

  bool finished() const noexcept { return simulated && status == SimulationStatus::kFinished; }
};

struct SweepResult {
  std::filesystem::path out_dir;
  std::vector<SweepRunOutcome> runs;  ///< in index order
  double wall_time_s = 0.0;           ///< [s] the whole sweep
  int jobs = 1;                       ///< threads used
  /// SweepOptions::stop was set: out_dir holds runs.csv with the runs that ended (finished or
  /// failed) only, sweep.yaml and a summary.md saying so; its marker says `state: interrupted`.
  bool interrupted = false;
  size_t kept = 0;  ///< the runs in runs.csv when interrupted
  /// Runs whose rows a resume read back from out_dir (not run by this call); wall_time_s and
  /// the runs per second are this call's.
  size_t resumed = 0;
  /// A resume found out_dir complete: nothing ran and nothing was written.
  bool already_complete = false;

  size_t Finished() const;
  size_t Forbidden() const;  ///< runs not simulated because a design rule forbids their E
};

/// Runs every run (jobs at a time) into out_dir, written as the sweep goes so that it can be
/// resumed (src/io/sweep_folder.h): sweep.yaml at once, each run's row appended to runs.csv
/// and flushed as the run ends; at the end runs.csv in index order, summary.md and
/// summary.json. Refuses a non-empty out_dir without force before running anything
/// (InputError); with force the old folder (handy's) is moved aside and removed once the sweep
/// is complete. A run that fails numerically is a row with status failed, not an error. With
/// SweepOptions::resume, completes out_dir instead.
SweepResult RunSweep(const Sweep& sweep, const std::vector<SweepRun>& runs,
                     const std::filesystem::path& out_dir, const SweepOptions& options);

/// Runs one run as RunSweep does: its own scenario, model, controller and simulator (runs
/// share nothing mutable, so the outcome does not depend on the thread or process); a failure
/// is an outcome, never an exception. Status kInterrupted when options.stop stopped it.
SweepRunOutcome RunSweepRun(const Sweep& sweep, const SweepRun& run, const SweepOptions& options);

/// The outcome a row of runs.csv says (RunsCsvRow of a run of this sweep, with its newline),
/// exact, and its run index; InputError when the text is no row of this sweep.
SweepRunOutcome SweepRowOutcome(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                const std::string& row, size_t* index);

/// The sweep file as resolved: every key explicit, base as an absolute path, numbers in full
/// precision; the command line's overrides as comments. LoadSweep of it gives the same runs.
std::string ResolvedSweepYaml(const Sweep& sweep);

}  // namespace handy::io
