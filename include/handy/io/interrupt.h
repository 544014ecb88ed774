// Stopping a command cleanly on SIGINT / SIGTERM (docs/configuration.md, "Interrupting a
// command"). The CLI installs the handlers; the signal only sets a flag, which the simulator
// reads at every step boundary (Simulator::Run's `stop`) and the study and sweep workers read
// before each run, so that a stop is a normal return with status kInterrupted, never a write
// cut in the middle. A second signal of the same kind ends the process at once (the default
// action comes back after the first).
#pragma once

#include <atomic>
#include <string>

namespace handy::io {

/// Installs the SIGINT and SIGTERM handlers that set the stop flag (and restore the default
/// action for a second signal).
void InstallStopHandlers() noexcept;

/// The flag the handlers set; pass it as RunOptions::stop, StudyOptions::stop, ...
const std::atomic<bool>* StopFlag() noexcept;

/// The signal that set the flag (SIGINT, SIGTERM), 0 when none did.
int StopSignal() noexcept;

/// "SIGINT", "SIGTERM", or "signal N".
std::string SignalName(int signal);

/// The environment variable of the test hooks: "WHERE:FOLDER" holds the process the first
/// time it reaches WHERE, after creating FOLDER/ready, until FOLDER/go exists; WHERE is
/// `commit` (before an output folder's final rename), `run` (at 1 % of a run's steps), `row`
/// (after a sweep's first finished run), `row-N` (after the sweep's N-th row is on disk),
/// `sweep-start` (the sweep folder written, no run started) or `half-row` (half of a sweep's
/// first row written). For tests that race a second writer against the process or signal or
/// kill it at a known point (tests/app/output_safety_test.cc, signals_test.cc,
/// sweep_resume_test.cc).
inline constexpr char kTestPauseVariable[] = "HANDY_TEST_PAUSE";

/// Whether the test hook is set for `where` (read once per process).
bool TestPauseSet(const char* where) noexcept;
/// Holds the process at `where` as kTestPauseVariable says (the first time only); returns at
/// once when the hook is not set for `where`.
void TestPause(const char* where) noexcept;

}  // namespace handy::io
