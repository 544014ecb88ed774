// Output folders (handy run, compare, sweep): where a command writes, and how it replaces what
// was there without losing anything (docs/configuration.md, "Output folders").
//
//   CheckOutputFolder(out, force);        // before any simulation: every path problem named
//   StagedFolder staged(out, force);      // .NAME.partial-PID beside out, with the marker
//   ... write into staged.path() ...
//   staged.Commit();                      // renamed into place; a folder that appeared
//                                         // meanwhile is refused (without force)
//
// Every folder handy writes holds the marker file kOutputMarker; --force replaces only a
// folder that holds it, and never /, the working folder, a folder above it or a repository.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace handy::io {

struct Scenario;

/// The file handy puts in every output folder it writes: --force replaces only folders that
/// hold it.
inline constexpr char kOutputMarker[] = ".handy-output";

/// The output folder appeared while the command ran (another writer committed it first): not
/// bad input but a lost race, so the CLI exits 1 (std::runtime_error), not 2. what() is
/// "DIR: the output folder appeared while this command ran ...".
class FolderAppearedError : public std::runtime_error {
 public:
  FolderAppearedError(const std::filesystem::path& dir, const std::string& what)
      : std::runtime_error(dir.string() + ": " + what) {}
};

/// Whether `name` can be one folder name: letters, digits, _ - . +, 1 to 64 characters, not
/// starting with '.' or '-' (so never ".", "..", a path or a hidden or option-like name).
bool IsFolderName(const std::string& name);

/// out/<scenario name>, the default folder of handy run; throws InputError at the scenario's
/// `name` (its file, or the --set that gave it) when the name is not IsFolderName.
std::filesystem::path DefaultRunFolder(const Scenario& scenario);

/// Checks, before anything runs, that `dir` can be written (and replaced with force). Throws
/// InputError naming the path when: it is empty, ".", "..", /, the working folder or a folder
/// above it, or a git repository; it is a symbolic link; a folder on the way is a file or a
/// dangling link, or no folder can be created where it would go; it exists and is not a
/// folder; it is a non-empty folder and force is false; with force, it does not hold
/// kOutputMarker.
void CheckOutputFolder(const std::filesystem::path& dir, bool force);

/// Writes kOutputMarker into `folder`: who wrote it, the process id, `state` ("writing",
/// "complete", "interrupted", "running"), and `resumable: yes` for a sweep folder that
/// `handy sweep --resume` can complete (such a folder is never removed as stale).
void WriteOutputMarker(const std::filesystem::path& folder, const std::string& state,
                       bool resumable = false);

/// The value of `key` ("state", "pid", "resumable") in the marker of `folder`; empty when the
/// folder has no marker or the marker no such line.
std::string OutputMarkerValue(const std::filesystem::path& folder, const std::string& key);

/// Removes the staging folders (.NAME.partial-PID) and replaced folders (.NAME.old-PID, once
/// NAME exists) that processes which are no longer running left in `parent`, when they hold
/// kOutputMarker and it does not say `resumable: yes`. Returns how many were removed.
int RemoveStaleStagingFolders(const std::filesystem::path& parent);

/// A hidden sibling folder of `target` to write into, with the marker in it; Commit() renames
/// it to target. So a failed command leaves no half-written output, and an old folder stays
/// until the new one is complete. The destructor removes it when not committed, and the
/// folders above it that it created (`out/`), when they are empty.
class StagedFolder {
 public:
  /// CheckOutputFolder(target, force), then creates the folders above target, removes stale
  /// staging folders beside it and creates the staging folder. Throws InputError naming the
  /// path that cannot be created.
  StagedFolder(const std::filesystem::path& target, bool force);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& path() const noexcept { return path_; }
  /// Puts the staging folder in target's place (after the test hook TestPause("commit"),
  /// interrupt.h). Without force, a target that appeared since
  /// the check (another writer) is not replaced: FolderAppearedError naming it, and this folder
  /// is removed. With force, a target is replaced only when it holds kOutputMarker. `state` goes
  /// into the marker: "complete", or "interrupted" for a sweep that kept its finished runs.
  void Commit(const char* state = "complete");

 private:
  std::filesystem::path target_, parent_, path_;
  std::filesystem::path created_;  // the highest folder above target that this created, if any
  bool force_;
  bool committed_ = false;
};

}  // namespace handy::io
