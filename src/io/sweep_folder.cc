#include "sweep_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "handy/io/input_error.h"
#include "handy/io/interrupt.h"
#include "handy/io/output_folder.h"
#include "handy/io/sweep_report.h"
#include "handy/io/yaml_reader.h"

#include "batch_common.h"

namespace handy::io::detail {

namespace fs = std::filesystem;

namespace {

constexpr char kInfoFile[] = ".handy-sweep.yaml";

InputError FolderError(const fs::path& where, const std::string& what) {
  return InputError(where.string(), "", what);
}

/// The end of the CSV record starting at `from` (the position after its unquoted newline), or
/// npos when the text ends first (a record cut short).
size_t RecordEnd(const std::string& text, size_t from) {
  bool quoted = false;
  for (size_t k = from; k < text.size(); ++k) {
    if (text[k] == '"') quoted = !quoted;  // "" inside a quoted field toggles twice
    if (text[k] == '\n' && !quoted) return k + 1;
  }
  return std::string::npos;
}

/// The fields of one CSV record (RFC 4180, without its newline).
std::vector<std::string> CsvFields(std::string_view record) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t k = 0; k < record.size(); ++k) {
    const char c = record[k];
    if (quoted) {
      if (c == '"' && k + 1 < record.size() && record[k + 1] == '"') {
        fields.back() += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

bool ParseNumber(const std::string& s, double* x) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *x);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

template <typename Int>
bool ParseInteger(const std::string& s, Int* x) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *x);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

/// The outcome a row's fields say, or why they cannot be one. `at` is the field of `status`.
std::optional<SweepRunOutcome> OutcomeOf(const std::vector<std::string>& f, size_t at,
                                         std::string* why) {
  SweepRunOutcome o;
  const std::string& status = f[at];
  o.message = f[at + 1];
  const bool has_numbers = !f[at + 2].empty();
  if (status == "finished" || (status == "failed" && has_numbers)) {
    o.simulated = true;
    // A failed run's kind of failure is not in the row; any status but kFinished is failed.
    o.status = status == "finished" ? SimulationStatus::kFinished : SimulationStatus::kDiverged;
  } else if (status == "forbidden") {
    o.forbidden = true;
  } else if (status != "failed") {
    *why = "status '" + status + "' (expected finished, failed or forbidden)";
    return std::nullopt;
  }
  if (!o.simulated) return o;
  size_t k = at + 2;
  bool ok = ParseInteger(f[k++], &o.metrics.steps);
  ok = ok && ParseNumber(f[k++], &o.metrics.sim_time_s);
  ok = ok && ParseNumber(f[k++], &o.wall_time_s);
  ok = ok && ParseNumber(f[k++], &o.steps_per_second);
  for (const MetricField& m : kMetricFields) ok = ok && ParseNumber(f[k++], &(o.metrics.*m.member));
  if (!ok) {
    *why = "a metric that is not a number";
    return std::nullopt;
  }
  return o;
}

/// The text of a line for a message: at most 80 characters, control characters escaped.
std::string Excerpt(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  const bool cut = line.size() > 80;
  return QuotedText(std::string(line.substr(0, 80))) + (cut ? "..." : "");
}

/// Every line of a file but the first.
std::string AfterFirstLine(const std::string& text) {
  const size_t nl = text.find('\n');
  return nl == std::string::npos ? "" : text.substr(nl + 1);
}

/// "line K: 'A' in DIR, 'B' for this sweep" for the first line where two texts differ.
std::string FirstDifference(const std::string& theirs, const std::string& ours) {
  std::istringstream a(theirs), b(ours);
  std::string la, lb;
  for (int line = 2;; ++line) {  // the texts start at the second line of sweep.yaml
    const bool ha = static_cast<bool>(std::getline(a, la));
    const bool hb = static_cast<bool>(std::getline(b, lb));
    if (!ha && !hb) return "";
    if (!ha) la = "(end of file)";
    if (!hb) lb = "(end of file)";
    if (la != lb) {
      return fmt::format("line {} is {} there and {} for this sweep", line, QuotedText(la),
                         QuotedText(lb));
    }
  }
}

std::string ReadWhole(const fs::path& file, bool* ok) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  *ok = static_cast<bool>(in) || in.eof();
  return s.str();
}

std::string InfoYaml(const SweepFolderInfo& info) {
  YAML::Node n(YAML::NodeType::Map);
  n["sweep_file"] = info.sweep_file;
  n["base"] = info.base;
  YAML::Node set(YAML::NodeType::Sequence);
  for (const std::string& kv : info.cli_overrides) set.push_back(kv);
  n["cli_overrides"] = set;
  n["runs"] = info.runs;
  n["shard"] = fmt::format("{}/{}", info.shard_index, info.shard_count);
  if (info.jobs > 0) {
    n["wall_time_s"] = info.wall_time_s;
    n["jobs"] = info.jobs;
  }
  return "# handy sweep's record of what this folder's rows belong to (docs/configuration.md,\n"
         "# \"Resuming a sweep\"); sweep.yaml is the sweep itself.\n" +
         EmitYaml(n);
}

/// Writes `text` to `file` through a temporary file renamed over it (never half a file).
void ReplaceFile(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
  WriteText(tmp, text);
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw std::runtime_error("cannot write " + file.string() + ": " + ec.message());
}

/// Opens runs.csv for appending and locks it; -1 with errno EWOULDBLOCK when another process
/// holds the lock.
int OpenLocked(const fs::path& file, int flags) {
  const int fd = ::open(file.c_str(), flags | O_WRONLY | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    return -1;
  }
  return fd;
}

/// Whether another process holds the lock of DIR/runs.csv (a sweep writing it).
bool Locked(const fs::path& dir) {
  const int fd = ::open((dir / "runs.csv").c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return locked;
}

bool HoldsUnfinishedSweep(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kInfoFile, ec) && OutputMarkerValue(dir, "resumable") == "yes";
}

}  // namespace

std::string SweepYamlDifference(const std::string& theirs, const std::string& ours) {
  return FirstDifference(AfterFirstLine(theirs), AfterFirstLine(ours));
}

SweepFolderInfo ReadSweepFolderInfo(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FolderError(dir, "no such folder");
  if (OutputMarkerValue(dir, "state").empty()) {
    throw FolderError(dir,
                      std::string("not a folder handy wrote (no ") + kOutputMarker + " marker)");
  }
  for (const char* name : {kInfoFile, "sweep.yaml", "runs.csv"}) {
    if (!fs::is_regular_file(dir / name, ec)) {
      throw FolderError(dir, std::string("not a sweep folder (no ") + name + ")");
    }
  }
  SweepFolderInfo info;
  const std::string file = (dir / kInfoFile).string();
  try {
    const YAML::Node n = LoadYamlFile(file);
    info.sweep_file = n["sweep_file"].as<std::string>();
    info.base = n["base"].as<std::string>();
    for (const YAML::Node& kv : n["cli_overrides"])
      info.cli_overrides.push_back(kv.as<std::string>());
    info.runs = n["runs"].as<size_t>();
    const SweepShard shard = ParseSweepShard(n["shard"].as<std::string>());
    info.shard_index = shard.index;
    info.shard_count = shard.count;
    if (n["wall_time_s"]) info.wall_time_s = n["wall_time_s"].as<double>();
    if (n["jobs"]) info.jobs = n["jobs"].as<int>();
  } catch (const std::exception& e) {
    throw InputError(file, "", std::string("not what handy writes: ") + e.what());
  }
  return info;
}

SweepRows ParseSweepRows(const Sweep& sweep, const std::vector<SweepRun>& runs,
                         const std::string& text, const std::string& file,
                         const SweepShard& shard) {
  SweepRows rows;
  rows.outcomes.resize(runs.size());
  const std::string header = RunsCsvHeader(sweep);
  if (text.compare(0, header.size(), header) != 0) {
    throw InputError(file, "",
                     fmt::format("the header is not this sweep's: expected {}, found {}",
                                 Excerpt(header), Excerpt(text.substr(0, text.find('\n')))));
  }
  const size_t fields = CsvFields(std::string_view(header).substr(0, header.size() - 1)).size();
  // The status column: after index, the grid columns and the drawn numbers.
  size_t status_at = 1 + sweep.monte_carlo.Components();
  for (const SweepGridAxis& a : sweep.grid) status_at += a.columns.size();

  size_t at = header.size();
  for (size_t line = 2; at < text.size(); ++line) {
    const size_t end = RecordEnd(text, at);
    if (end == std::string::npos) {  // cut by a kill: redone
      rows.damaged_tail = true;
      rows.damaged_text = text.substr(at);
      break;
    }
    const std::string record = text.substr(at, end - at);
    const std::vector<std::string> f =
        CsvFields(std::string_view(record).substr(0, record.size() - 1));
    auto refuse = [&](const std::string& why) {
      return InputError(
          file, "",
          fmt::format("line {} is not a row of this sweep ({}): {}", line, why, Excerpt(record)));
    };
    size_t index = 0;
    if (f.size() != fields) throw refuse(fmt::format("{} fields, expected {}", f.size(), fields));
    if (!ParseInteger(f[0], &index) || index >= runs.size()) {
      throw refuse(fmt::format("index {} (expected 0 to {})", QuotedText(f[0]), runs.size() - 1));
    }
    std::string why;
    std::optional<SweepRunOutcome> o = OutcomeOf(f, status_at, &why);
    if (!o) throw refuse(why);
    // Written again from what it was read as, a row of this sweep gives the same text.
    if (RunsCsvRow(sweep, runs[index], *o) != record) {
      throw refuse(fmt::format("it is not the row handy writes for run {}", index));
    }
    if (rows.outcomes[index]) throw refuse(fmt::format("run {} has a row already", index));
    if (!shard.Contains(index)) {
      throw refuse(fmt::format("run {} is not in shard {}/{}", index, shard.index, shard.count));
    }
    rows.outcomes[index] = std::move(o);
    ++rows.rows;
    at = end;
    rows.good_bytes = end;
  }
  if (rows.good_bytes == 0) rows.good_bytes = header.size();
  return rows;
}

SweepFolder SweepFolder::Create(const fs::path& dir, bool force, const Sweep& sweep,
                                const SweepFolderInfo& info) {
  std::error_code ec;
  if (fs::is_directory(dir, ec) && Locked(dir)) {
    throw FolderError(dir, fmt::format("another handy process (pid {}) is writing this sweep "
                                       "folder; wait for it or choose another --out",
                                       OutputMarkerValue(dir, "pid")));
  }
  if (!force && HoldsUnfinishedSweep(dir)) {
    throw FolderError(dir,
                      "the folder holds an unfinished sweep (its marker says resumable): "
                      "'--resume " +
                          dir.string() + "' completes it, --force starts it over");
  }
  CheckOutputFolder(dir, force);
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw FolderError(parent, "cannot create the folder: " + ec.message());
  RemoveStaleStagingFolders(parent);

  SweepFolder f;
  f.dir_ = dir;
  f.info_ = info;
  if (fs::exists(fs::symlink_status(dir, ec))) {
    if (fs::is_empty(dir, ec)) {
      fs::remove(dir, ec);
    } else {
      // --force (CheckOutputFolder refused it otherwise): the old folder goes aside now and
      // is removed once this sweep is complete (as stale by a later command if it is not).
      f.old_ = parent / fmt::format(".{}.old-{}", dir.filename().string(), ::getpid());
      fs::remove_all(f.old_, ec);
      fs::rename(dir, f.old_, ec);
      if (ec) throw FolderError(dir, "cannot move the old folder aside: " + ec.message());
    }
  }
  if (::mkdir(dir.c_str(), 0777) != 0) {
    if (errno == EEXIST) {
      throw FolderAppearedError(dir,
                                "the output folder appeared while this command ran (another "
                                "handy writing it?); it was not replaced: choose another --out");
    }
    throw FolderError(dir, std::string("cannot create the output folder: ") + std::strerror(errno));
  }
  WriteOutputMarker(dir, "running", /*resumable=*/true);
  WriteText(dir / "sweep.yaml", ResolvedSweepYaml(sweep));
  WriteText(dir / kInfoFile, InfoYaml(info));
  WriteText(dir / "runs.csv", RunsCsvHeader(sweep));
  f.fd_ = OpenLocked(dir / "runs.csv", 0);
  if (f.fd_ < 0) {
    throw std::runtime_error("cannot open " + (dir / "runs.csv").string() + ": " +
                             std::strerror(errno));
  }
  return f;
}

SweepFolder SweepFolder::Resume(const fs::path& dir, const Sweep& sweep,
                                const std::vector<SweepRun>& runs, const SweepFolderInfo& info,
                                SweepRows* rows) {
  SweepFolderInfo stored;
  try {
    stored = ReadSweepFolderInfo(dir);
  } catch (const InputError& e) {
    throw InputError(e.where(), e.key(), "--resume: " + e.message());
  }
  bool ok = true;
  const std::string theirs = ReadWhole(dir / "sweep.yaml", &ok);
  if (!ok) throw FolderError(dir / "sweep.yaml", "cannot read it");
  const std::string diff = SweepYamlDifference(theirs, ResolvedSweepYaml(sweep));
  if (!diff.empty()) {
    throw FolderError(dir, "--resume: the folder holds another sweep (its sweep.yaml differs: " +
                               diff + "); nothing was changed");
  }
  if (stored.shard_index != info.shard_index || stored.shard_count != info.shard_count) {
    throw FolderError(dir, fmt::format("--resume: the folder holds shard {}/{} of the sweep, and "
                                       "this command runs shard {}/{} (--shard; 0/1 is the whole "
                                       "sweep)",
                                       stored.shard_index, stored.shard_count, info.shard_index,
                                       info.shard_count));
  }
  if (Locked(dir)) {
    throw FolderError(dir, fmt::format("--resume: another handy process (pid {}) is writing it",
                                       OutputMarkerValue(dir, "pid")));
  }
  SweepFolder f;
  f.dir_ = dir;
  f.info_ = info;
  f.complete_ = OutputMarkerValue(dir, "state") == "complete";
  const std::string csv = ReadWhole(dir / "runs.csv", &ok);
  if (!ok) throw FolderError(dir / "runs.csv", "cannot read it");
  *rows = ParseSweepRows(sweep, runs, csv, (dir / "runs.csv").string(),
                         SweepShard{info.shard_index, info.shard_count});
  if (f.complete_) return f;  // nothing to run and nothing to write
  f.fd_ = OpenLocked(dir / "runs.csv", 0);
  if (f.fd_ < 0) {
    throw FolderError(dir / "runs.csv",
                      errno == EWOULDBLOCK
                          ? "--resume: another handy process is writing it"
                          : std::string("cannot open it: ") + std::strerror(errno));
  }
  // A row cut by a kill is cut off: its run is redone.
  if (rows->good_bytes < csv.size() && ::ftruncate(f.fd_, static_cast<off_t>(rows->good_bytes))) {
    throw std::runtime_error("cannot cut the damaged last line off " + (dir / "runs.csv").string() +
                             ": " + std::strerror(errno));
  }
  WriteOutputMarker(dir, "running", /*resumable=*/true);
  return f;
}

SweepFolder::SweepFolder(SweepFolder&& o) noexcept
    : dir_(std::move(o.dir_)),
      old_(std::move(o.old_)),
      info_(std::move(o.info_)),
      fd_(o.fd_),
      complete_(o.complete_) {
  o.fd_ = -1;
}

SweepFolder::~SweepFolder() {
  if (fd_ >= 0) ::close(fd_);
}

bool SweepFolder::Append(const std::string& row) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_.empty()) return false;
  size_t written = 0;
  auto write_up_to = [&](size_t end) {
    while (written < end) {
      const ssize_t n = ::write(fd_, row.data() + written, end - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = fmt::format("cannot append a row to {}: {}", (dir_ / "runs.csv").string(),
                             std::strerror(errno));
        return false;
      }
      written += static_cast<size_t>(n);
    }
    return true;
  };
  if (TestPauseSet("half-row")) {  // tests/app/sweep_resume_test.cc kills the process here
    if (!write_up_to(row.size() / 2)) return false;
    TestPause("half-row");
  }
  return write_up_to(row.size());
}

std::string SweepFolder::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void SweepFolder::MarkInterrupted(const std::string& summary_md) {
  ReplaceFile(dir_ / "summary.md", summary_md);
  WriteOutputMarker(dir_, "interrupted", /*resumable=*/true);
}

void SweepFolder::Complete(const std::string& runs_csv, const std::string& summary_md,
                           const std::string& summary_json, double wall_time_s, int jobs) {
  ReplaceFile(dir_ / "summary.md", summary_md);
  if (!summary_json.empty()) ReplaceFile(dir_ / "summary.json", summary_json);
  ReplaceFile(dir_ / "runs.csv", runs_csv);
  info_.wall_time_s = wall_time_s;
  info_.jobs = jobs;
  ReplaceFile(dir_ / kInfoFile, InfoYaml(info_));
  WriteOutputMarker(dir_, "complete");
  complete_ = true;
  std::error_code ec;
  if (!old_.empty()) fs::remove_all(old_, ec);
}

}  // namespace handy::io::detail
