// `mpirun -n N handy sweep SWEEP ...`: the runs of a sweep handed out over MPI ranks
// (docs/configuration.md, "MPI"). Rank 0 checks everything, writes the sweep folder and hands
// out one run at a time to whichever thread asks (its own and every other rank's), so long
// and short runs spread by themselves; the rows come back to rank 0 as runs.csv text and are
// appended as they arrive, so the outputs are the threaded sweep's whatever N. Built only with
// MPI (app/mpi/sweep_mpi.cc); without it (app/mpi/sweep_no_mpi.cc) a handy started by mpirun
// with more than one process refuses to run.
#pragma once

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "handy/io/sweep.h"

namespace handy::cli {

/// The MPI processes of this run: size 1 when not started by mpirun (or one process).
struct MpiWorld {
  int rank = 0;
  int size = 1;
};

/// The announcement of rank 0 that there is nothing to run (a --resume of a complete folder):
/// the other ranks end with exit code 0.
inline constexpr int kMpiNothingToRun = -1;

/// Whether this handy was built with MPI.
bool HaveMpi() noexcept;

/// The world size mpirun announced in the environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE,
/// PMIX_SIZE), 1 when none did. MPI itself is initialised only when this is above 1.
inline int LaunchedProcesses() noexcept {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  }
  return 1;
}

/// Whether mpirun (or srun) started this process, as one process or more.
inline bool LaunchedByMpirun() noexcept {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

/// The CPUs this process may run on (its affinity; mpirun binds each rank to one core by
/// default when it starts one or two), 0 when unknown.
inline int AllowedCpus() noexcept {
#ifdef CPU_COUNT
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
#endif
  return 0;
}

/// One MPI session of a sweep command: MPI_Init_thread in the constructor (when
/// LaunchedProcesses() > 1), MPI_Finalize in the destructor.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  const MpiWorld& world() const noexcept { return world_; }

  /// Rank 0: tells the other ranks whether the sweep goes ahead (code 0), has nothing to run
  /// (kMpiNothingToRun) or failed (the exit code); once only (later calls do nothing).
  void Announce(int code);
  /// Ranks > 0: waits (without spinning) for rank 0's Announce and returns its code.
  int AwaitAnnouncement();
  /// Ends every rank at once (MPI_Abort) after an error on rank 0 once the sweep started.
  [[noreturn]] void Abort(int code);

  /// Rank 0: the SweepOptions::executor that hands out `todo` over every rank (this one's
  /// `jobs` threads included) and passes each row that comes back to `ended`.
  int Execute(const io::Sweep& sweep, const std::vector<io::SweepRun>& runs,
              const io::SweepOptions& options, const std::vector<size_t>& todo,
              const io::SweepRunEnded& ended);
  /// Ranks > 0: runs what rank 0 hands out on `jobs` threads until it says done.
  void Work(const io::Sweep& sweep, const std::vector<io::SweepRun>& runs,
            const io::SweepOptions& options);

 private:
  MpiWorld world_;
  bool initialised_ = false;
  bool announced_ = false;
};

}  // namespace handy::cli
