// handy merge DIR...: join the shard folders of one sweep (handy sweep FILE --shard i/N) into
// the outputs the whole sweep writes: runs.csv, summary.md, summary.json, sweep.yaml and the
// figure. The logic is in src/io/sweep_merge.cc.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "handy/io/sweep_merge.h"

namespace handy::cli {
namespace {

namespace fs = std::filesystem;

struct MergeCommandOptions {
  std::vector<std::string> dirs;
  std::string out;
  bool force = false;
  bool no_plots = false;
  bool quiet = false;
};

int RunMergeCommand(const MergeCommandOptions& o) {
  std::vector<fs::path> dirs(o.dirs.begin(), o.dirs.end());
  // Everything is read and checked before anything is written.
  const io::SweepShards shards = io::ReadSweepShards(dirs);
  const fs::path out = o.out.empty() ? fs::path("out") / shards.sweep.name : fs::path(o.out);
  io::WriteMergedSweep(shards, out, o.force);
  if (!o.quiet) {
    const size_t finished = shards.result.Finished();
    std::printf("sweep %s: %zu shards merged: %zu runs, %zu finished, %zu failed\n",
                shards.sweep.name.c_str(), shards.dirs.size(), shards.runs.size(), finished,
                shards.runs.size() - finished - shards.result.Forbidden());
  }
  return PrintSweepOutputs(out, o.no_plots);
}

}  // namespace

void RegisterMergeCommand(CommandSet& commands) {
  auto o = std::make_shared<MergeCommandOptions>();
  CLI::App* cmd = commands.Add(
      "merge",
      "Join the shard folders of one sweep (handy sweep SWEEP --shard i/N, i = 0 .. N-1) into "
      "the outputs of the whole sweep: runs.csv, summary.md, summary.json, sweep.yaml and the "
      "figure, as 'handy sweep SWEEP' writes them.",
      [o] { return RunMergeCommand(*o); });
  cmd->add_option("dirs", o->dirs, "the N shard folders, in any order")->required();
  cmd->add_option("--out,-o", o->out, "output folder (default out/<sweep name>)")
      ->check(NonEmpty("a folder path"));
  cmd->add_flag("--force,-f", o->force, "replace an output folder that handy wrote");
  cmd->add_flag("--no-plots", o->no_plots, "do not call scripts/plot_sweep.py");
  cmd->add_flag("--quiet,-q", o->quiet, "print no summary (paths and errors only)");
  cmd->footer(
      "Example:\n"
      "  for i in 0 1 2; do handy sweep studies/sweep-hr-speed-current.yaml --shard $i/3 & done; "
      "wait\n"
      "  handy merge out/sweep-hr-speed-current.shard-*-of-3 --out out/sweep-hr-speed-current\n"
      "Refused (exit 2, nothing written): shards of different sweeps or shard counts, a shard "
      "missing or given twice, a shard not complete.");
}

}  // namespace handy::cli
