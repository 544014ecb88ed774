// `handy merge DIR...`: the shard folders of one sweep (`handy sweep FILE --shard i/N`, each
// run i in shard i mod N) joined into the outputs the whole sweep writes (docs/configuration.md,
// "Shards and job arrays").
//
//   SweepShards shards = ReadSweepShards({"out/s.shard-0-of-2", "out/s.shard-1-of-2"});
//   WriteMergedSweep(shards, "out/s", /*force=*/false);
#pragma once

#include <filesystem>
#include <vector>

#include "handy/io/sweep.h"

namespace handy::io {

/// The shards of one sweep, read back and checked.
struct SweepShards {
  Sweep sweep;                 ///< as the shards ran it (the sweep file as given, base, --set)
  std::vector<SweepRun> runs;  ///< ExpandSweep(sweep)
  SweepResult result;          ///< every run's outcome, from the shards' rows
  std::vector<std::filesystem::path> dirs;  ///< the folders, in shard order
};

/// Reads the shard folders (any order). Throws InputError naming the folder and what is
/// wrong, before anything is written: a folder that is no sweep folder handy wrote; shards of
/// different sweeps (sweep.yaml differs: another file, seed, grid, --set) or of different
/// shard counts; a shard given twice; a shard missing; a shard not complete (its missing
/// runs, and the --resume that completes it); a row that is not one of the shard's runs.
SweepShards ReadSweepShards(const std::vector<std::filesystem::path>& dirs);

/// Writes runs.csv, summary.md, summary.json and sweep.yaml of the whole sweep into `out`,
/// as RunSweep does (staged, renamed at the end; a non-empty out refused without force):
/// the same bytes as the sweep run in one piece but for the wall-clock figures (wall_time_s:
/// the longest shard's; jobs: the shards' threads added up).
void WriteMergedSweep(const SweepShards& shards, const std::filesystem::path& out, bool force);

}  // namespace handy::io
