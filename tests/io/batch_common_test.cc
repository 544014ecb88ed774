// The shared pieces of study and sweep (src/io/batch_common.h): the thread pool runs every
// index exactly once whatever the number of threads, and a run's input error is mapped to
// the override it is about (the last one applied whose key covers the error's); the one check
// that a path read from an input is a regular file (WhyNotAFile, ScenarioFileAt), which never
// throws; a value's flow text reads back as the same value.
#include "io/batch_common.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "testing/cli.h"

namespace handy::io::detail {
namespace {

using handy::testing::TempDir;
using handy::testing::WriteFile;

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

// Each kind of path an input may give, with the reason the errors print (the system's text for
// a name longer than NAME_MAX, 255 bytes on Linux, is strerror(ENAMETOOLONG)).
TEST(FlowText, ReadsBackAsTheSameValueEvenWhenItStartsLikeADocumentMarker) {
  // A file's value becomes an override's text, which is parsed again as a document of its own:
  // "... 0.35" inside a flow list is a string, alone it was the document end (null).
  const YAML::Node list = YAML::Load("[0.25, ... 0.35, ..., ---, --- a, ----, ...x, 'q', [1, 2]]");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string text = FlowText(list[i]);
    const YAML::Node back = YAML::Load(text);
    ASSERT_EQ(back.Type(), list[i].Type()) << i << ": " << text;
    if (list[i].IsScalar()) EXPECT_EQ(back.Scalar(), list[i].Scalar()) << i << ": " << text;
  }
  EXPECT_EQ(FlowText(list[0]), "0.25");  // plain where plain reads back: numbers stay numbers
  EXPECT_EQ(FlowText(list[5]), "----");
  EXPECT_EQ(FlowText(list[1]), "\"... 0.35\"");
  EXPECT_EQ(FlowText(list[8]), "[1, 2]");
}

TEST(WhyNotAFile, SaysWhyAndNeverThrows) {
  const TempDir dir;
  const std::string file = WriteFile(dir.path() / "v.yaml", "mass: 1\n");
  std::filesystem::create_directory(dir.path() / "folder");
  EXPECT_EQ(WhyNotAFile(file), std::nullopt);
  EXPECT_EQ(WhyNotAFile(dir / "folder"), "is not a file");
  EXPECT_EQ(WhyNotAFile(dir / "none.yaml"), "does not exist");
  EXPECT_EQ(WhyNotAFile(dir / "none/v.yaml"), "does not exist");
  const std::string too_long = dir / (std::string(300, 'v') + ".yaml");
  ASSERT_THROW((void)std::filesystem::is_regular_file(too_long), std::filesystem::filesystem_error);
  EXPECT_EQ(
      WhyNotAFile(too_long),
      "cannot be read (" + std::make_error_code(std::errc::filename_too_long).message() + ")");
  EXPECT_EQ(WhyNotAFile("a\nmulti-line\ntext"), "does not exist");
  EXPECT_EQ(WhyNotAFile(""), "does not exist");
}

TEST(ScenarioFileAt, IsTheRegularFileRelativeToTheFolderOrAnErrorAtTheKey) {
  const TempDir dir;
  const std::string scenario = WriteFile(dir.path() / "scenarios/s.yaml", "name: s\n");
  std::filesystem::create_directory(dir.path() / "folder");
  const auto at = [&](const std::string& value) {
    const std::string study = WriteFile(dir.path() / "cases/st.yaml", "base: '" + value + "'\n");
    YamlReader r = OpenBatchFile(study);
    return ScenarioFileAt(r, "base", dir.path() / "cases");
  };
  EXPECT_EQ(at("../scenarios/s.yaml"), scenario);
  EXPECT_EQ(at(dir.path().string() + "/scenarios/./s.yaml"), scenario);  // absolute
  for (const std::string& bad :
       {std::string("../folder"), std::string("../none.yaml"), std::string(300, 'v') + ".yaml"}) {
    try {
      at(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      const std::string expected = "base: no such scenario file: " +
                                   (dir.path() / "cases" / bad).lexically_normal().string();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find(dir.path().string() + "/cases/st.yaml"), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace handy::io::detail
