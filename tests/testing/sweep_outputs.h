// Comparing the outputs of two sweep folders (runs.csv, summary.json, summary.md, sweep.yaml)
// as docs/configuration.md says they must agree whatever the path they took (threads,
// resume, shards and merge, MPI ranks): equal but for the wall-clock figures, which no two
// runs share (runs.csv's wall_time_s and steps_per_second; summary.json's wall_time_s,
// runs_per_second and jobs; summary.md's "T s with N jobs (R runs/s)").
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace handy::testing {

/// runs.csv with the wall_time_s and steps_per_second fields emptied (header kept).
std::string RunsCsvWithoutWallClock(const std::string& csv);
/// summary.json reformatted without wall_time_s, runs_per_second and jobs.
std::string SummaryJsonWithoutWallClock(const std::string& json);
/// summary.md with "T s with N jobs (R runs/s)" replaced by "(wall clock)".
std::string SummaryMdWithoutWallClock(const std::string& md);

/// "" when the four outputs of the two folders agree but for the wall clock; else the first
/// file that differs and how (for a test's message).
std::string SweepOutputsDiffer(const std::filesystem::path& a, const std::filesystem::path& b);

/// The small sweep of the resume, shard and MPI tests: 2 s runs of paper-hr on a grid of 4
/// points (the last fails numerically at once: pitched at 85 deg and pitching) times `samples`
/// draws of the current, seeded with `seed`. Runs differ in length of work; a failed run is a
/// row like the others.
std::string SmallSweepText(int seed, int samples = 2);

/// Every path under `dir` with its type and a hash of its content (to check nothing changed).
std::map<std::string, std::string> FolderSnapshot(const std::filesystem::path& dir);

}  // namespace handy::testing
