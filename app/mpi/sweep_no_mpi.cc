// handy built without MPI (CMake did not find it; Debian: libopenmpi-dev): the sweep runs on
// one machine (threads, --shard); app/sweep_mpi.h's session is that of one process.
#include <cstdlib>
#include <stdexcept>

#include "app/sweep_mpi.h"

namespace handy::cli {

bool HaveMpi() noexcept { return false; }

MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
void MpiSession::Announce(int) {}
int MpiSession::AwaitAnnouncement() { return 0; }
void MpiSession::Abort(int code) { std::exit(code); }
int MpiSession::Execute(const io::Sweep&, const std::vector<io::SweepRun>&, const io::SweepOptions&,
                        const std::vector<size_t>&, const io::SweepRunEnded&) {
  throw std::logic_error("MpiSession::Execute without MPI");
}
void MpiSession::Work(const io::Sweep&, const std::vector<io::SweepRun>&, const io::SweepOptions&) {
  throw std::logic_error("MpiSession::Work without MPI");
}

}  // namespace handy::cli
