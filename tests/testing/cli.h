// Helpers to run the handy CLI from tests (the binary at HANDY_CLI, run in the source tree so
// that scenario paths like scenarios/paper-hp.yaml work) and to make scratch folders.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace handy::testing {

struct CliResult {
  int exit_code = -1;  ///< the program's exit status (-1: it did not exit normally)
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr
};

/// Runs `handy ARGS...` (no shell) with the working folder HANDY_SOURCE_DIR.
CliResult RunCli(const std::vector<std::string>& args);
/// The same in the working folder `cwd`.
CliResult RunCliIn(const std::filesystem::path& cwd, const std::vector<std::string>& args);

/// A handy process started in the background (no shell), for tests that act while it runs
/// (send it a signal, race a second writer against it). Its stdout and stderr go to files.
class CliProcess {
 public:
  /// Starts `handy ARGS...` in `cwd` with the extra environment variables `env` (NAME, VALUE);
  /// with `program`, `PROGRAM ARGS...` instead (mpirun in tests/app/sweep_mpi_test.cc).
  CliProcess(const std::filesystem::path& cwd, const std::vector<std::string>& args,
             const std::vector<std::pair<std::string, std::string>>& env = {},
             const std::string& program = "");
  /// Kills (SIGKILL) and reaps the process if Wait() was not called.
  ~CliProcess();
  CliProcess(const CliProcess&) = delete;
  CliProcess& operator=(const CliProcess&) = delete;

  int pid() const noexcept { return pid_; }
  /// Sends `signal` to the process.
  void Signal(int signal) const;
  /// Waits for the process to end; exit_code is 128 + N when signal N ended it.
  CliResult Wait();
  /// What it has written to stdout / stderr so far.
  std::string Out() const;
  std::string Err() const;

 private:
  std::filesystem::path capture_;
  int pid_ = -1;
  bool reaped_ = false;
};

/// Polls every 10 ms until `ready()` is true or `timeout_s` seconds have passed; returns the
/// last value of ready(). (A wait for something another process does, not a timed assertion.)
bool WaitUntil(const std::function<bool()>& ready, double timeout_s);

/// A fresh empty folder under the system temp folder, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const noexcept { return path_; }
  /// path() / name as a string.
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// Writes text to a file (creating folders); returns the path.
std::string WriteFile(const std::filesystem::path& file, const std::string& text);
/// The whole file as a string (empty if it cannot be read).
std::string ReadFile(const std::filesystem::path& file);

}  // namespace handy::testing
