// The MPI runner of handy sweep (app/sweep_mpi.h), built when CMake finds MPI. Rank 0 is the
// only one that reads the folder or writes: its main thread answers the other ranks' threads
// (one run index per request, the row of the previous run riding on the request) while its
// own `jobs` threads take runs from the same queue. A worker's thread asks for its next run
// as it starts one (kAhead), so the answer is there when the run ends and rank 0 can look for
// requests once a millisecond; it posts each request with the receive of its answer under one
// mutex (MPI_THREAD_SERIALIZED), so answers never cross. No rank waits in a blocking MPI
// call, which OpenMPI spins in: it tests and sleeps (docs/configuration.md, "MPI").
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#include "app/sweep_mpi.h"
#include "handy/io/interrupt.h"
#include "handy/io/sweep_report.h"

namespace handy::cli {
namespace {

enum Tag : int {
  kHello = 1,    ///< worker rank -> 0: its thread count (int)
  kRequest = 2,  ///< worker thread, idle -> 0: the row of its previous run ("" at first / none)
  kWork = 3,     ///< 0 -> worker thread: the index of a run to run (uint64)
  kDone = 4,     ///< 0 -> worker thread: nothing more (the answer to kRequest only)
  kAhead = 5,    ///< worker thread, starting a run -> 0: as kRequest, for the run after it
  kLater = 6,    ///< 0 -> worker thread: no run ahead (few are left): ask when idle (kRequest)
};

/// How often rank 0's main thread looks for the other ranks' requests. A thread asks for its
/// next run as it starts one, so only its first and its last requests wait for this.
constexpr std::chrono::milliseconds kServePoll{1};
/// How often a worker's thread looks for rank 0's answer while it waits for it, after
/// kTestsBeforeSleeping tests in a row (with 3, the answer to a run ahead was found at once
/// after every run of the paper mission; with 1, never: 50 to 100 us of sleep a run).
constexpr std::chrono::microseconds kAnswerPoll{50};
constexpr int kTestsBeforeSleeping = 4;

bool Interrupted(const io::SweepRunOutcome& o) {
  return o.simulated && o.status == SimulationStatus::kInterrupted;
}

}  // namespace

bool HaveMpi() noexcept { return true; }

MpiSession::MpiSession() {
  if (LaunchedProcesses() <= 1) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_.size);
  if (provided < MPI_THREAD_SERIALIZED) {
    std::fprintf(stderr,
                 "handy: error: this MPI does not support threads (MPI_THREAD_SERIALIZED)\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

MpiSession::~MpiSession() {
  if (!initialised_) return;
  if (world_.rank == 0) Announce(1);  // an early error: let the others go
  MPI_Finalize();
}

void MpiSession::Announce(int code) {
  if (announced_ || world_.size <= 1 || world_.rank != 0) return;
  announced_ = true;
  // Nonblocking on both sides: a blocking and a nonblocking collective never match.
  MPI_Request request;
  MPI_Ibcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  MPI_Wait(&request, MPI_STATUS_IGNORE);
}

int MpiSession::AwaitAnnouncement() {
  // Rank 0 checks the sweep first (seconds for a big grid): wait without spinning.
  int code = 0;
  MPI_Request request;
  MPI_Ibcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  for (int done = 0; !done;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return code;
}

void MpiSession::Abort(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // not reached
}

int MpiSession::Execute(const io::Sweep& sweep, const std::vector<io::SweepRun>& runs,
                        const io::SweepOptions& options, const std::vector<size_t>& todo,
                        const io::SweepRunEnded& ended) {
  Announce(0);
  std::mutex queue;
  size_t next = 0;
  bool stopping = false;
  // The next run, when at least `left` are left.
  const auto take = [&](size_t left) -> std::optional<size_t> {
    std::lock_guard<std::mutex> lock(queue);
    if (stopping || (options.stop && options.stop->load()) || todo.size() - next < left) return {};
    return todo[next++];
  };
  const auto finish = [&](size_t i, io::SweepRunOutcome&& o) {
    if (!ended(i, std::move(o))) {
      std::lock_guard<std::mutex> lock(queue);
      stopping = true;
    }
  };
  try {
    // This rank's own threads.
    std::vector<std::thread> threads;
    for (int j = 0; j < std::max(options.jobs, 1); ++j) {
      try {
        threads.emplace_back([&] {
          while (const std::optional<size_t> i = take(1)) {
            io::SweepRunOutcome o = io::RunSweepRun(sweep, runs[*i], options);
            if (!Interrupted(o)) finish(*i, std::move(o));
          }
        });
      } catch (const std::system_error&) {
        break;  // no more threads: the others share the work
      }
    }
    // The other ranks' threads, until each has been told it is done.
    int hellos = 0, remote_threads = 0, dones = 0;
    std::string row;
    while (hellos < world_.size - 1 || dones < remote_threads) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(kServePoll);
        continue;
      }
      if (status.MPI_TAG == kHello) {
        int n = 0;
        MPI_Recv(&n, 1, MPI_INT, status.MPI_SOURCE, kHello, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        remote_threads += n;
        ++hellos;
        continue;
      }
      const bool ahead = status.MPI_TAG == kAhead;
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      row.resize(static_cast<size_t>(length));
      MPI_Recv(row.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (!row.empty()) {
        size_t i = 0;
        io::SweepRunOutcome o = io::SweepRowOutcome(sweep, runs, row, &i);
        finish(i, std::move(o));
      }
      // A run ahead only while every thread can still have one: with fewer left, the idle
      // threads take them (a run ahead waits for the run before it).
      const size_t all_threads = threads.size() + static_cast<size_t>(remote_threads);
      uint64_t index = 0;
      if (const std::optional<size_t> i = take(ahead ? all_threads : 1)) {
        index = *i;
        MPI_Send(&index, 1, MPI_UINT64_T, status.MPI_SOURCE, kWork, MPI_COMM_WORLD);
      } else if (ahead) {
        MPI_Send(&index, 1, MPI_UINT64_T, status.MPI_SOURCE, kLater, MPI_COMM_WORLD);
      } else {
        MPI_Send(&index, 1, MPI_UINT64_T, status.MPI_SOURCE, kDone, MPI_COMM_WORLD);
        ++dones;
      }
    }
    for (std::thread& t : threads) t.join();
    return static_cast<int>(threads.size()) + remote_threads;
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "handy: error: %s (MPI rank 0; the job is aborted, the rows on disk stay)\n",
                 e.what());
    Abort(1);
  }
}

void MpiSession::Work(const io::Sweep& sweep, const std::vector<io::SweepRun>& runs,
                      const io::SweepOptions& options) {
  std::mutex mpi;
  const auto worker = [&] {
    // A thread's one request in flight: its row (kept until sent) and its answer.
    std::string sending;
    uint64_t answer = 0;
    MPI_Request requests[2];
    const auto post = [&](Tag tag, std::string& row) {
      sending.swap(row);
      row.clear();
      // The answer's receive is posted with the request, under one lock: rank 0 answers a
      // rank's requests in the order they were sent, and MPI matches them in that order.
      std::lock_guard<std::mutex> lock(mpi);
      MPI_Isend(sending.data(), static_cast<int>(sending.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD,
                &requests[0]);
      MPI_Irecv(&answer, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &requests[1]);
    };
    // The answer's tag. Blocking MPI_Send and MPI_Recv spin (OpenMPI polls its shared-memory
    // and network transports) until rank 0 has taken the request and answered: test and sleep.
    // OpenMPI completes the two requests over several progress calls (tests): the first few
    // come at once, so that an answer already there (the run ahead) costs no sleep.
    const auto wait = [&]() -> int {
      MPI_Status status[2];
      for (int done = 0, tests = 1;; ++tests) {
        {
          std::lock_guard<std::mutex> lock(mpi);
          MPI_Testall(2, requests, &done, status);
        }
        if (done) return status[1].MPI_TAG;
        if (tests >= kTestsBeforeSleeping) std::this_thread::sleep_for(kAnswerPoll);
      }
    };
    std::string row;  // the previous run's row, sent with the next request
    std::optional<uint64_t> next;
    for (;;) {
      if (!next) {
        post(kRequest, row);
        if (wait() == kDone) return;
        next = answer;
      }
      const uint64_t index = *next;
      if (index >= runs.size()) {
        std::fprintf(stderr, "handy: error: MPI rank %d was handed run %llu of %zu\n", world_.rank,
                     static_cast<unsigned long long>(index), runs.size());
        Abort(1);
      }
      post(kAhead, row);  // the run after this one, answered while this one runs
      const io::SweepRunOutcome o = io::RunSweepRun(sweep, runs[index], options);
      row = Interrupted(o) ? std::string() : io::RunsCsvRow(sweep, runs[index], o);
      io::TestPause("mpi-worker-row");  // tests/app/sweep_mpi_test.cc kills this rank here
      if (wait() == kWork) {
        next = answer;
      } else {
        next.reset();  // kLater
      }
    }
  };
  // Every thread counted in the hello asks until it is told done; the hello goes once the
  // threads are started (a thread the system refuses is not counted).
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(options.jobs, 1); ++j) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      break;
    }
  }
  {
    const int count = static_cast<int>(threads.size()) + 1;
    std::lock_guard<std::mutex> lock(mpi);
    MPI_Send(&count, 1, MPI_INT, 0, kHello, MPI_COMM_WORLD);
  }
  worker();
  for (std::thread& t : threads) t.join();
}

}  // namespace handy::cli
