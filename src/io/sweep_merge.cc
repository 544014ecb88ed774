#include "handy/io/sweep_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "handy/io/input_error.h"
#include "handy/io/output_folder.h"
#include "handy/io/sweep_report.h"

#include "batch_common.h"
#include "sweep_folder.h"

namespace handy::io {

namespace fs = std::filesystem;

namespace {

std::string ReadAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One shard folder, read.
struct Shard {
  fs::path dir;
  detail::SweepFolderInfo info;
  std::string sweep_yaml;
};

}  // namespace

SweepShards ReadSweepShards(const std::vector<fs::path>& dirs_in) {
  if (dirs_in.empty()) throw InputError("merge", "", "expected the shard folders to merge");
  std::vector<Shard> shards;
  for (const fs::path& d : dirs_in) {
    Shard s;
    s.dir = detail::Normalized(d);
    s.info = detail::ReadSweepFolderInfo(s.dir);  // a sweep folder handy wrote, or InputError
    s.sweep_yaml = ReadAll(s.dir / "sweep.yaml");
    shards.push_back(std::move(s));
  }
  // One sweep: every sweep.yaml alike (but for the first line, the file as given), one count.
  const Shard& first = shards.front();
  for (const Shard& s : shards) {
    const std::string diff = detail::SweepYamlDifference(s.sweep_yaml, first.sweep_yaml);
    if (!diff.empty()) {
      throw InputError(s.dir.string(), "",
                       fmt::format("a shard of another sweep than {} (sweep.yaml differs: {})",
                                   first.dir.string(), diff));
    }
    if (s.info.cli_overrides != first.info.cli_overrides) {
      throw InputError(
          s.dir.string(), "",
          fmt::format("a shard of the sweep run with other --set than {}", first.dir.string()));
    }
    if (s.info.shard_count != first.info.shard_count) {
      throw InputError(s.dir.string(), "",
                       fmt::format("shard {}/{}, while {} is shard {}/{}: the shards of one "
                                   "sweep have the same count",
                                   s.info.shard_index, s.info.shard_count, first.dir.string(),
                                   first.info.shard_index, first.info.shard_count));
    }
  }
  const size_t count = first.info.shard_count;
  std::vector<const Shard*> by_index(count, nullptr);
  for (const Shard& s : shards) {
    const Shard*& slot = by_index[s.info.shard_index];
    if (slot) {
      throw InputError(s.dir.string(), "",
                       fmt::format("shard {}/{} is given twice: {} and {}", s.info.shard_index,
                                   count, slot->dir.string(), s.dir.string()));
    }
    slot = &s;
  }
  for (size_t i = 0; i < count; ++i) {
    if (!by_index[i]) {
      std::string given;
      for (const Shard& s : shards)
        given += fmt::format("{}{}/{} in {}", given.empty() ? "" : ", ", s.info.shard_index, count,
                             s.dir.string());
      throw InputError("merge", "",
                       fmt::format("shard {}/{} is missing (given: {}); run it with --shard {}/{}",
                                   i, count, given, i, count));
    }
  }

  SweepShards out;
  // The sweep as the shards ran it: sweep.yaml reads back to the same runs; the file as given,
  // the base as resolved and the command line's --set come from .handy-sweep.yaml.
  out.sweep = LoadSweep((first.dir / "sweep.yaml").string(), first.info.cli_overrides);
  out.sweep.file = first.info.sweep_file;
  out.sweep.base = first.info.base;
  out.runs = ExpandSweep(out.sweep);
  if (out.runs.size() != first.info.runs) {
    throw InputError(first.dir.string(), "",
                     fmt::format("sweep.yaml expands to {} runs, .handy-sweep.yaml says {}",
                                 out.runs.size(), first.info.runs));
  }
  out.result.runs.resize(out.runs.size());
  out.result.jobs = 0;
  for (size_t i = 0; i < count; ++i) {
    const Shard& s = *by_index[i];
    out.dirs.push_back(s.dir);
    const SweepShard shard{i, count};
    const detail::SweepRows rows = detail::ParseSweepRows(
        out.sweep, out.runs, ReadAll(s.dir / "runs.csv"), (s.dir / "runs.csv").string(), shard);
    std::vector<size_t> missing;
    for (size_t r = i; r < out.runs.size(); r += count) {
      if (rows.outcomes[r]) {
        out.result.runs[r] = *rows.outcomes[r];
      } else {
        missing.push_back(r);
      }
    }
    if (!missing.empty() || OutputMarkerValue(s.dir, "state") != "complete") {
      std::string list;
      for (size_t k = 0; k < missing.size() && k < 5; ++k)
        list += fmt::format("{}{}", k ? ", " : "", missing[k]);
      if (missing.size() > 5) list += ", ...";
      throw InputError(s.dir.string(), "",
                       fmt::format("shard {}/{} is not complete ({} of its {} runs have no row{}): "
                                   "'handy sweep {} --shard {}/{} --resume {}' completes it",
                                   i, count, missing.size(), shard.Runs(out.runs.size()),
                                   list.empty() ? "" : ": " + list, s.info.sweep_file, i, count,
                                   s.dir.string()));
    }
    out.result.wall_time_s = std::max(out.result.wall_time_s, s.info.wall_time_s);
    out.result.jobs += s.info.jobs;
  }
  out.result.jobs = std::max(out.result.jobs, 1);
  return out;
}

void WriteMergedSweep(const SweepShards& shards, const fs::path& out_in, bool force) {
  const fs::path out = detail::Normalized(out_in);
  for (const fs::path& d : shards.dirs) {
    std::error_code ec;
    if (fs::equivalent(d, out, ec)) {
      throw InputError(out.string(), "", "the merged folder cannot be one of the shards");
    }
  }
  CheckOutputFolder(out, force);
  StagedFolder staged(out, force);
  const fs::path& dir = staged.path();
  detail::WriteText(dir / "runs.csv", RunsCsv(shards.sweep, shards.runs, shards.result));
  detail::WriteText(dir / "summary.md",
                    SweepSummaryMarkdown(shards.sweep, shards.runs, shards.result));
  detail::WriteText(dir / "summary.json",
                    SweepSummaryJson(shards.sweep, shards.runs, shards.result));
  detail::WriteText(dir / "sweep.yaml", ReadAll(shards.dirs.front() / "sweep.yaml"));
  staged.Commit();
}

}  // namespace handy::io
