#include "handy/io/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_NOREPLACE (glibc >= 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <system_error>

#include "handy/common/version.h"
#include "handy/io/input_error.h"
#include "handy/io/interrupt.h"
#include "handy/io/scenario.h"
#include "handy/io/yaml_reader.h"

#include "batch_common.h"

namespace handy::io {

namespace fs = std::filesystem;
using detail::Normalized;

namespace {

InputError Refuse(const fs::path& dir, const std::string& what) {
  return InputError(dir.string(), "", what);
}

// Longest folder name accepted as the last component of an output path: the staging folder
// adds "." and ".partial-PID" and must still fit in a file name (255 bytes on Linux).
constexpr size_t kMaxOutputNameBytes = 200;

/// Whether `inner` is `outer` or lies below it (both absolute and canonical).
bool IsWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin(), o = outer.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

/// What a symbolic link points to, for messages.
std::string LinkTarget(const fs::path& link) {
  std::error_code ec;
  const fs::path to = fs::read_symlink(link, ec);
  return ec ? std::string("?") : to.string();
}

/// Refuses the folders --out must never name, whatever they hold: /, the working folder and
/// the folders above it (replacing them would take the user's tree), and git repositories.
void CheckNotProtected(const fs::path& dir) {
  const std::string leaf = dir.filename().string();
  if (dir == dir.root_path())
    throw Refuse(dir, "refusing to write over / (give a folder below it)");
  if (leaf.empty() || leaf == "." || leaf == "..") {
    throw Refuse(dir,
                 "refusing to write over the working folder or a folder above it (give the "
                 "name of the folder to write, e.g. out/run)");
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) return;  // the checks of the path below name the problem
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  if (canonical == canonical.root_path()) {
    throw Refuse(dir, "refusing to write over / (give a folder below it)");
  }
  if (!ec && IsWithin(cwd, canonical)) {
    throw Refuse(dir,
                 "refusing to write over the working folder or a folder above it (give the "
                 "name of the folder to write, e.g. out/run)");
  }
  if (fs::exists(fs::symlink_status(canonical / ".git", ec))) {
    throw Refuse(dir, "refusing to write over a git repository (it holds .git)");
  }
}

/// The first folder on the way to `dir` that exists (checking that every existing step is a
/// folder or a link to one); "." for a relative path whose folders do not exist yet.
fs::path ExistingAncestor(const fs::path& dir) {
  std::error_code ec;
  for (fs::path p = dir.parent_path();; p = p.parent_path()) {
    if (p.empty()) return ".";
    const fs::file_status st = fs::symlink_status(p, ec);
    if (fs::is_symlink(st)) {
      const fs::file_status to = fs::status(p, ec);
      if (!fs::exists(to)) {
        throw Refuse(dir, "cannot create the output folder: " + p.string() +
                              " is a symbolic link to " + LinkTarget(p) + ", which does not exist");
      }
      if (!fs::is_directory(to)) {
        throw Refuse(dir, "cannot create the output folder: " + p.string() + " is not a folder");
      }
      return p;
    }
    if (fs::is_directory(st)) return p;
    if (fs::exists(st)) {
      throw Refuse(dir, "cannot create the output folder: " + p.string() + " is not a folder");
    }
    if (p == p.parent_path()) return p;
  }
}

/// Tries to create (and removes) a folder in `where`: the one sure test that the output can be
/// written there (permissions, read-only or virtual file systems such as /proc).
void ProbeWritable(const fs::path& dir, const fs::path& where) {
  const fs::path probe = where / (".handy-probe-" + std::to_string(::getpid()));
  if (::mkdir(probe.c_str(), 0700) != 0 && errno != EEXIST) {
    throw Refuse(dir, "cannot create a folder in " + where.string() + ": " + std::strerror(errno));
  }
  ::rmdir(probe.c_str());
}

bool ProcessIsAlive(long pid) {
  if (pid <= 0 || pid > 4194304) return false;  // above Linux's PID_MAX_LIMIT
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

void WriteMarker(const fs::path& folder, const char* state) { WriteOutputMarker(folder, state); }

bool HoldsMarker(const fs::path& folder) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(folder / kOutputMarker, ec));
}

/// rename(2) that fails with EEXIST when `to` exists (renameat2 RENAME_NOREPLACE), so that a
/// folder another writer created after our check is never replaced. File systems without it
/// (EINVAL) get a check and a plain rename, which still fails on a non-empty folder.
int RenameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return -1;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(to, ec))) {
    errno = EEXIST;
    return -1;
  }
  return std::rename(from.c_str(), to.c_str());
}

FolderAppearedError Appeared(const fs::path& target) {
  return FolderAppearedError(
      target,
      "the output folder appeared while this command ran (another handy writing it?); "
      "it was not replaced: choose another --out, or use --force to replace it");
}

InputError NotHandys(const fs::path& target) {
  return Refuse(target, std::string("--force replaces only a folder handy wrote (one holding ") +
                            kOutputMarker +
                            "), and this one is not: remove it yourself, or choose another --out");
}

}  // namespace

void WriteOutputMarker(const fs::path& folder, const std::string& state, bool resumable) {
  // Written beside and renamed over the old one, so that a kill never leaves half a marker.
  const fs::path tmp = folder / (std::string(kOutputMarker) + ".tmp");
  std::ofstream out(tmp, std::ios::binary);
  out << "# Written by handy: 'handy ... --force' may replace this folder (docs/configuration.md,\n"
         "# \"Output folders\"). Delete this file to keep handy from ever replacing it.\n"
      << "written_by: handy " << kVersion << "\n"
      << "pid: " << ::getpid() << "\n"
      << "state: " << state << "\n";
  if (resumable) out << "resumable: yes\n";
  out.close();
  std::error_code ec;
  if (out) fs::rename(tmp, folder / kOutputMarker, ec);
  if (!out || ec) throw std::runtime_error("cannot write " + (folder / kOutputMarker).string());
}

std::string OutputMarkerValue(const fs::path& folder, const std::string& key) {
  std::ifstream in(folder / kOutputMarker, std::ios::binary);
  std::string line;
  const std::string prefix = key + ": ";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  return "";
}

bool IsFolderName(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] == '.' || name[0] == '-') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == '+';
  });
}

fs::path DefaultRunFolder(const Scenario& scenario) {
  if (!IsFolderName(scenario.name)) {
    const std::string message =
        "expected a name usable as a folder name (letters, digits, _ - . +; at most 64, not "
        "starting with '.' or '-'), got " +
        QuotedText(scenario.name) + " (the run is written to out/<name> unless --out is given)";
    if (scenario.source) throw YamlReader::ErrorAtPath(*scenario.source, "name", message);
    throw InputError("scenario", "name", message);
  }
  return fs::path("out") / scenario.name;
}

void CheckOutputFolder(const fs::path& dir_in, bool force) {
  if (dir_in.empty()) throw InputError("--out", "", "expected a folder path, got an empty text");
  const fs::path dir = Normalized(dir_in);
  CheckNotProtected(dir);
  if (dir.filename().string().size() > kMaxOutputNameBytes) {
    throw Refuse(
        dir, "the folder name is longer than " + std::to_string(kMaxOutputNameBytes) + " bytes");
  }
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (fs::is_symlink(st)) {
    const bool dangling = !fs::exists(fs::status(dir, ec));
    throw Refuse(dir, "a symbolic link to " + LinkTarget(dir) +
                          (dangling ? ", which does not exist" : "") +
                          ": give the folder itself as the output (a link is not replaced)");
  }
  ProbeWritable(dir, ExistingAncestor(dir));
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw Refuse(dir, "the output path exists and is not a folder");
  if (fs::is_empty(dir, ec)) return;
  if (!force) throw Refuse(dir, "the output folder is not empty; use --force to replace it");
  if (!HoldsMarker(dir)) throw NotHandys(dir);
}

int RemoveStaleStagingFolders(const fs::path& parent) {
  static const std::regex kStaging(R"(\.(.+)\.(partial|old)-([0-9]{1,10}))");
  int removed = 0;
  std::error_code ec;
  for (auto it = fs::directory_iterator(parent, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, kStaging)) continue;
    if (ProcessIsAlive(std::stol(m[3].str()))) continue;
    std::error_code e2;
    if (!fs::is_directory(it->symlink_status(e2)) || !HoldsMarker(it->path())) continue;
    if (OutputMarkerValue(it->path(), "resumable") == "yes") continue;  // --resume completes it
    // A replaced folder is removed only once its replacement is in place.
    if (m[2] == "old" && !fs::exists(parent / m[1].str(), e2)) continue;
    if (fs::remove_all(it->path(), e2) != static_cast<std::uintmax_t>(-1) && !e2) ++removed;
  }
  return removed;
}

StagedFolder::StagedFolder(const fs::path& target, bool force)
    : target_(Normalized(target)), force_(force) {
  CheckOutputFolder(target_, force);
  parent_ = target_.parent_path();
  if (parent_.empty()) parent_ = ".";
  std::error_code ec;
  // The highest folder on the way that does not exist yet: removed again (when empty) if this
  // folder is never committed, so that a failed or interrupted command leaves nothing at all.
  for (fs::path p = parent_; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    created_ = p;
  }
  fs::create_directories(parent_, ec);
  if (ec) throw Refuse(parent_, "cannot create the folder: " + ec.message());
  RemoveStaleStagingFolders(parent_);
  path_ = parent_ / ("." + target_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(path_, ec);
  if (!fs::create_directory(path_, ec) || ec) {
    throw Refuse(path_, "cannot create the staging folder: " + ec.message());
  }
  WriteMarker(path_, "writing");
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (committed_) return;
  fs::remove_all(path_, ec);
  if (created_.empty()) return;
  for (fs::path p = parent_;; p = p.parent_path()) {  // up to created_, each only when empty
    if (!fs::remove(p, ec) || ec || p == created_ || p.empty()) break;
  }
}

void StagedFolder::Commit(const char* state) {
  TestPause("commit");  // tests/app/output_safety_test.cc: a second writer goes first
  WriteMarker(path_, state);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target_, ec);
  if (!fs::exists(st)) {
    if (RenameNoReplace(path_, target_) == 0) {
      committed_ = true;
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY) {
      throw Refuse(target_,
                   std::string("cannot rename the staging folder to it: ") + std::strerror(errno));
    }
    if (!force_) throw Appeared(target_);
  } else if (!fs::is_directory(st)) {
    throw FolderAppearedError(target_,
                              "the output path appeared while this command ran and is not a "
                              "folder");
  } else if (!force_) {
    // Empty at the check: rename(2) replaces an empty folder and fails on a non-empty one, so
    // one that another writer filled meanwhile is never replaced.
    if (std::rename(path_.c_str(), target_.c_str()) == 0) {
      committed_ = true;
      return;
    }
    if (errno == EEXIST || errno == ENOTEMPTY) throw Appeared(target_);
    throw Refuse(target_,
                 std::string("cannot rename the staging folder to it: ") + std::strerror(errno));
  }
  // --force: replace a folder handy wrote, only now that the new one is complete; the old one
  // goes last, and comes back if the new one cannot take its place.
  if (!fs::is_empty(target_, ec) && !HoldsMarker(target_)) throw NotHandys(target_);
  const fs::path old =
      parent_ / ("." + target_.filename().string() + ".old-" + std::to_string(::getpid()));
  fs::remove_all(old, ec);
  if (std::rename(target_.c_str(), old.c_str()) != 0) {
    throw Refuse(target_, std::string("cannot move the old folder aside: ") + std::strerror(errno));
  }
  if (RenameNoReplace(path_, target_) != 0) {
    const int error = errno;
    std::rename(old.c_str(), target_.c_str());
    if (error == EEXIST || error == ENOTEMPTY) throw Appeared(target_);
    throw Refuse(target_,
                 std::string("cannot rename the staging folder to it: ") + std::strerror(error));
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace handy::io
