// The folder a sweep writes as it goes (docs/configuration.md, "Resuming a sweep"): each run's
// row is appended to runs.csv and flushed as the run ends, so that a sweep killed at any
// moment (SIGKILL included) keeps every finished row, and `--resume DIR` runs only what is
// missing. Private to the io module: RunSweep (src/io/sweep.cc) is its user.
//
//   DIR/.handy-output      marker: state running | interrupted | complete, resumable: yes | no
//   DIR/.handy-sweep.yaml  what the rows belong to: the sweep file as given, base, --set, shard
//   DIR/sweep.yaml         the resolved sweep (its identity: a resume compares it)
//   DIR/runs.csv           header, then the rows in the order the runs ended; rewritten in
//                          index order once every run has ended
#pragma once

#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "handy/io/sweep.h"

namespace handy::io::detail {

/// The rows of a runs.csv read back.
struct SweepRows {
  /// Per run index: the outcome its row says (metrics exact: every number is written in the
  /// shortest text that reads back to the same double), or empty when the file has no row.
  std::vector<std::optional<SweepRunOutcome>> outcomes;
  size_t rows = 0;            ///< rows read
  size_t good_bytes = 0;      ///< length of the header and the rows read
  bool damaged_tail = false;  ///< text after the last row that is no row (a cut last line)
  std::string damaged_text;   ///< that text, for the message
};

/// Reads runs.csv text of `sweep` (expanded to `runs`). The header must be RunsCsvHeader; each
/// row must be one RunsCsvRow of a run (written again from what it was read as, it gives the
/// same text: so a row of another sweep, with other grid values, draws or overrides, or a
/// number not in the text handy writes, is refused); an index may appear once. Text after the last
/// complete line (a row cut by a kill: no newline, or a quote left open) is the damaged tail, not
/// an error. Throws InputError naming `file`, the line and what was found.
/// With a shard, a row of a run outside it is refused too.
SweepRows ParseSweepRows(const Sweep& sweep, const std::vector<SweepRun>& runs,
                         const std::string& text, const std::string& file,
                         const SweepShard& shard = {});

/// "" when two sweep.yaml texts are of the same sweep (every line but the first, which names
/// the sweep file as it was given); else "line K is 'A' there and 'B' for this sweep".
std::string SweepYamlDifference(const std::string& theirs, const std::string& ours);

/// The metadata of a sweep folder (DIR/.handy-sweep.yaml).
struct SweepFolderInfo {
  std::string sweep_file;                   ///< the sweep file as the user gave it
  std::string base;                         ///< Sweep::base
  std::vector<std::string> cli_overrides;   ///< Sweep::cli_overrides
  size_t runs = 0;                          ///< runs of the whole sweep
  size_t shard_index = 0, shard_count = 1;  ///< --shard i/N (0/1: the whole sweep)
  /// Once complete: the wall time of the command that completed it [s] and its threads.
  double wall_time_s = 0.0;
  int jobs = 0;
};

/// DIR/.handy-sweep.yaml read back. Throws InputError naming DIR when it is no sweep folder
/// handy wrote (no marker, no sweep.yaml, runs.csv or .handy-sweep.yaml) or the file is not
/// what handy writes.
SweepFolderInfo ReadSweepFolderInfo(const std::filesystem::path& dir);

/// A sweep's output folder while it runs. Not copyable; Append may be called from any thread.
class SweepFolder {
 public:
  /// A new sweep in `dir`: refuses a folder holding an unfinished sweep without `force`
  /// (naming --resume), checks `dir` (CheckOutputFolder), creates it (with force, a folder
  /// handy wrote is moved aside to .NAME.old-PID, removed once this sweep is complete), writes
  /// the marker (state running, resumable), sweep.yaml, .handy-sweep.yaml and runs.csv's
  /// header, and locks runs.csv (flock) while this object lives.
  static SweepFolder Create(const std::filesystem::path& dir, bool force, const Sweep& sweep,
                            const SweepFolderInfo& info);
  /// An existing folder of the same sweep and shard: checks the marker, that no live process
  /// holds its lock, that sweep.yaml is this sweep's (every line but the first, which names
  /// the file as given) and .handy-sweep.yaml's shard and --set; reads runs.csv into `rows`
  /// and cuts a damaged tail off the file. InputError (nothing changed) otherwise.
  static SweepFolder Resume(const std::filesystem::path& dir, const Sweep& sweep,
                            const std::vector<SweepRun>& runs, const SweepFolderInfo& info,
                            SweepRows* rows);

  SweepFolder(SweepFolder&& other) noexcept;
  SweepFolder& operator=(SweepFolder&&) = delete;
  SweepFolder(const SweepFolder&) = delete;
  ~SweepFolder();

  const std::filesystem::path& path() const noexcept { return dir_; }
  /// Whether the marker says complete (a resume of a complete folder has nothing to do).
  bool complete() const noexcept { return complete_; }

  /// Appends one row to runs.csv with one write(2) (the test hook `half-row` writes half of
  /// it and holds the process there). Thread-safe. False when the write failed (error()
  /// says why); the folder stays resumable.
  bool Append(const std::string& row);
  /// The first write error, empty when none.
  std::string error() const;

  /// A stop by a signal: summary.md says so, the marker says state interrupted (resumable).
  void MarkInterrupted(const std::string& summary_md);
  /// Every run ended: runs.csv (in index order), summary.md and summary.json (not written when
  /// empty: a shard's) replace the files through temporary ones, .handy-sweep.yaml records the
  /// wall time and threads, the marker says complete, the replaced folder is removed.
  void Complete(const std::string& runs_csv, const std::string& summary_md,
                const std::string& summary_json, double wall_time_s, int jobs);

 private:
  SweepFolder() = default;
  std::filesystem::path dir_, old_;
  SweepFolderInfo info_;
  int fd_ = -1;  ///< runs.csv, O_APPEND, flock'ed
  bool complete_ = false;
  mutable std::mutex mutex_;
  std::string error_;
};

}  // namespace handy::io::detail
