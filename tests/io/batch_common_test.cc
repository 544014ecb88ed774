// The shared pieces of study and sweep (src/io/batch_common.h): the thread pool runs every
// index exactly once whatever the number of threads, and a run's input error is mapped to
// the override it is about (the last one applied whose key covers the error's).
#include "io/batch_common.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace handy::io::detail {
namespace {

TEST(ForEachIndex, RunsEveryIndexExactlyOnceOnAtMostJobsThreads) {
  for (const size_t count : {size_t{1}, size_t{2}, size_t{5}, size_t{100}}) {
    for (const int jobs : {1, 2, 3, 8}) {
      std::vector<std::atomic<int>> calls(count);
      std::mutex m;
      std::set<std::thread::id> threads;
      const size_t used = ForEachIndex(count, jobs, [&](size_t i) {
        ++calls[i];
        std::lock_guard<std::mutex> lock(m);
        threads.insert(std::this_thread::get_id());
      });
      EXPECT_EQ(used, std::min<size_t>(count, static_cast<size_t>(jobs)))
          << count << " runs, " << jobs << " jobs";
      EXPECT_LE(threads.size(), used);
      for (size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i], 1) << "index " << i;
    }
  }
}

TEST(ForEachIndex, NoWorkNoThreadAndBadJobsMeanOne) {
  int calls = 0;
  EXPECT_EQ(ForEachIndex(0, 4, [&](size_t) { ++calls; }), 0u);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(ForEachIndex(3, 0, [&](size_t) { ++calls; }), 1u);  // jobs < 1: the caller alone
  EXPECT_EQ(ForEachIndex(3, -5, [&](size_t) { ++calls; }), 1u);
  EXPECT_EQ(calls, 6);
}

TEST(ForEachIndex, WithOneJobTheIndicesRunInOrderOnTheCallersThread) {
  std::vector<size_t> order;
  const auto caller = std::this_thread::get_id();
  bool same_thread = true;
  ForEachIndex(4, 1, [&](size_t i) {
    order.push_back(i);
    same_thread = same_thread && std::this_thread::get_id() == caller;
  });
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2, 3}));
  EXPECT_TRUE(same_thread);
}

}  // namespace
}  // namespace handy::io::detail
