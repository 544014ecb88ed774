// The output folder rules of include/handy/io/output_folder.h, as library calls (the same
// rules seen from the command line, with hostile names and racing writers, are in
// tests/app/output_safety_test.cc).
#include "handy/io/output_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "testing/cli.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::WriteFile;

/// A pid no process can have (above Linux's PID_MAX_LIMIT, 2^22).
const std::string kDeadPid = "4194305";

/// The message of the exception `f` throws ("" when it throws none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(IsFolderName, OneVisibleFolderNameOfSafeCharacters) {
  for (const std::string& ok :
       std::vector<std::string>{"paper", "a-b_c.d+e", "7", std::string(64, 'x')})
    EXPECT_TRUE(IsFolderName(ok)) << ok;
  for (const std::string& bad :
       std::vector<std::string>{"", ".", "..", ".hidden", "-rf", "a/b", "../x", "a b", "a;b",
                                "caf\xc3\xa9", std::string(65, 'x')})
    EXPECT_FALSE(IsFolderName(bad)) << bad;
}

TEST(CheckOutputFolder, RefusesWhatMustNotBeWrittenOrReplacedNamingThePath) {
  TempDir dir;
  const fs::path tmp = dir.path();
  EXPECT_TRUE(Contains(ErrorOf([] { CheckOutputFolder("", false); }), "empty"));
  EXPECT_TRUE(Contains(ErrorOf([] { CheckOutputFolder("/", true); }), "/"));
  // The working folder and a folder above it: never replaced, even with force.
  EXPECT_FALSE(ErrorOf([] { CheckOutputFolder(".", true); }).empty());
  EXPECT_FALSE(ErrorOf([] { CheckOutputFolder("..", true); }).empty());
  // A git repository.
  fs::create_directories(tmp / "repo" / ".git");
  EXPECT_TRUE(Contains(ErrorOf([&] { CheckOutputFolder(tmp / "repo", true); }), "repo"));
  // A symbolic link is not followed.
  fs::create_directory(tmp / "real");
  fs::create_directory_symlink(tmp / "real", tmp / "link");
  EXPECT_TRUE(Contains(ErrorOf([&] { CheckOutputFolder(tmp / "link", false); }), "symbolic link"));
  // A file on the way, or in the place of the folder.
  WriteFile(tmp / "f.txt", "a file\n");
  EXPECT_TRUE(
      Contains(ErrorOf([&] { CheckOutputFolder(tmp / "f.txt" / "run", false); }), "not a folder"));
  EXPECT_TRUE(
      Contains(ErrorOf([&] { CheckOutputFolder(tmp / "f.txt", true); }), "is not a folder"));
  // A non-empty folder: only with force, and only when handy wrote it.
  WriteFile(tmp / "mine" / "notes.txt", "keep me\n");
  EXPECT_TRUE(Contains(ErrorOf([&] { CheckOutputFolder(tmp / "mine", false); }), "--force"));
  EXPECT_TRUE(Contains(ErrorOf([&] { CheckOutputFolder(tmp / "mine", true); }),
                       "replaces only a folder handy wrote"));
  WriteOutputMarker(tmp / "mine", "complete");
  EXPECT_EQ(ErrorOf([&] { CheckOutputFolder(tmp / "mine", true); }), "");
  EXPECT_FALSE(ErrorOf([&] { CheckOutputFolder(tmp / "mine", false); }).empty());
  // A new folder, and an empty one, need nothing.
  EXPECT_EQ(ErrorOf([&] { CheckOutputFolder(tmp / "new" / "run", false); }), "");
  EXPECT_EQ(ErrorOf([&] { CheckOutputFolder(tmp / "real", false); }), "");
}

TEST(OutputMarker, SaysWhoWroteItTheStateAndWhetherItCanBeResumed) {
  TempDir dir;
  WriteOutputMarker(dir.path(), "interrupted", true);
  EXPECT_EQ(OutputMarkerValue(dir.path(), "state"), "interrupted");
  EXPECT_EQ(OutputMarkerValue(dir.path(), "resumable"), "yes");
  EXPECT_EQ(OutputMarkerValue(dir.path(), "pid"), std::to_string(::getpid()));
  EXPECT_EQ(OutputMarkerValue(dir.path(), "colour"), "");
  WriteOutputMarker(dir.path(), "complete");  // replaces the marker as a whole
  EXPECT_EQ(OutputMarkerValue(dir.path(), "state"), "complete");
  EXPECT_EQ(OutputMarkerValue(dir.path(), "resumable"), "");
  EXPECT_EQ(OutputMarkerValue(dir.path() / "none", "state"), "");
}

TEST(RemoveStaleStagingFolders, OnlyFoldersHandyLeftBehindAndNothingResumableOrAlive) {
  TempDir dir;
  const fs::path p = dir.path();
  const auto staging = [&](const std::string& name, bool marker, bool resumable = false) {
    fs::create_directories(p / name);
    WriteFile(p / name / "timeseries.csv", "t\n0\n");
    if (marker) WriteOutputMarker(p / name, "writing", resumable);
  };
  staging(".a.partial-" + kDeadPid, true);                    // stale: removed
  staging(".b.partial-" + kDeadPid, false);                   // not handy's: kept
  staging(".c.partial-" + kDeadPid, true, true);              // resumable: kept
  staging(".d.partial-" + std::to_string(::getpid()), true);  // its writer runs: kept
  staging(".e.old-" + kDeadPid, true);                        // e not in place: kept
  staging(".f.old-" + kDeadPid, true);                        // f in place: removed
  fs::create_directory(p / "f");
  staging("g.partial-" + kDeadPid, true);  // not a staging name: kept
  EXPECT_EQ(RemoveStaleStagingFolders(p), 2);
  for (const std::string& kept :
       std::vector<std::string>{".b.partial-", ".c.partial-", ".e.old-", "g.partial-"})
    EXPECT_TRUE(fs::exists(p / (kept + kDeadPid))) << kept;
  EXPECT_TRUE(fs::exists(p / (".d.partial-" + std::to_string(::getpid()))));
  EXPECT_FALSE(fs::exists(p / (".a.partial-" + kDeadPid)));
  EXPECT_FALSE(fs::exists(p / (".f.old-" + kDeadPid)));
  EXPECT_EQ(RemoveStaleStagingFolders(p), 0);
}

TEST(StagedFolder, WritesBesideTheTargetAndLeavesNothingUnlessCommitted) {
  TempDir dir;
  const fs::path target = dir.path() / "out" / "run";
  fs::path staging;
  {
    StagedFolder staged(target, false);
    staging = staged.path();
    EXPECT_EQ(staging.parent_path(), target.parent_path());
    EXPECT_EQ(staging.filename().string(), ".run.partial-" + std::to_string(::getpid()));
    EXPECT_EQ(OutputMarkerValue(staging, "state"), "writing");
    WriteFile(staging / "metrics.json", "{}\n");
    EXPECT_FALSE(fs::exists(target));
  }  // not committed: a failed command leaves nothing
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(target));
  {
    StagedFolder staged(target, false);
    WriteFile(staged.path() / "metrics.json", "{\"a\": 1}\n");
    staged.Commit();
  }
  EXPECT_EQ(testing::ReadFile(target / "metrics.json"), "{\"a\": 1}\n");
  EXPECT_EQ(OutputMarkerValue(target, "state"), "complete");
  EXPECT_FALSE(fs::exists(staging));
}

TEST(StagedFolder, ATargetThatAppearedMeanwhileIsKeptUnlessForcedAndThenOnlyIfHandyWroteIt) {
  TempDir dir;
  const fs::path target = dir.path() / "run";
  {
    StagedFolder staged(target, false);
    WriteFile(target / "theirs.txt", "another writer\n");  // after the check, before the commit
    const std::string error = ErrorOf([&] { staged.Commit(); });
    EXPECT_TRUE(Contains(error, target.string())) << error;
    EXPECT_TRUE(Contains(error, "appeared")) << error;
  }
  EXPECT_EQ(testing::ReadFile(target / "theirs.txt"), "another writer\n");
  // With force, a folder that is not handy's is still not replaced...
  {
    StagedFolder staged(dir.path() / "run2", true);
    WriteFile(dir.path() / "run2" / "theirs.txt", "x\n");
    EXPECT_TRUE(Contains(ErrorOf([&] { staged.Commit(); }), "replaces only a folder handy wrote"));
  }
  EXPECT_TRUE(fs::exists(dir.path() / "run2" / "theirs.txt"));
  // ...and one handy wrote is replaced as a whole.
  WriteOutputMarker(target, "complete");
  {
    StagedFolder staged(target, true);
    WriteFile(staged.path() / "new.txt", "new\n");
    staged.Commit();
  }
  EXPECT_TRUE(fs::exists(target / "new.txt"));
  EXPECT_FALSE(fs::exists(target / "theirs.txt"));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();  // no staging or old left
}

}  // namespace
}  // namespace handy::io
