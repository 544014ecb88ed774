// handy view on the command line (app/cmd_view.cc): the page written from a run folder with the
// built viewer page (a stand-in page here; tests/viewer runs the real one in a browser), bad
// input as exit 2 with the folder named and nothing written, and a missing viewer page as
// exit 1 with what to install.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "testing/cli.h"

namespace handy {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::ReadFile;
using testing::RunCli;
using testing::TempDir;
using testing::WriteFile;

class ViewCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    ASSERT_EQ(RunCli({"run", "scenarios/paper-hr.yaml", "--out", *dir_ / "run", "--quiet", "--set",
                      "simulation.duration=1"})
                  .exit_code,
              0);
    page_ = WriteFile(dir_->path() / "page.html", "<html>@@HANDY_REPLAY_DATA@@</html>\n");
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override { ::setenv("HANDY_VIEWER_PAGE", page_.c_str(), 1); }
  void TearDown() override { ::unsetenv("HANDY_VIEWER_PAGE"); }
  static TempDir* dir_;
  static std::string page_;
};
TempDir* ViewCli::dir_ = nullptr;
std::string ViewCli::page_;

TEST_F(ViewCli, WritesThePageWithTheData) {
  TempDir out;
  const CliResult r = RunCli({"view", *dir_ / "run", "--out", out / "r.html"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("replay: " + out / "r.html" + " (1 run, 101 samples,"), std::string::npos)
      << r.out;
  const std::string html = ReadFile(out / "r.html");
  ASSERT_EQ(html.rfind("<html>", 0), 0u);
  ASSERT_EQ(html.substr(html.size() - 8), "</html>\n");
  const auto j = nlohmann::json::parse(html.substr(6, html.size() - 6 - 8));
  EXPECT_EQ(j["kind"], "run");
  EXPECT_EQ(j["runs"][0]["label"], "run");
  EXPECT_EQ(j["runs"][0]["solution"], "yaw");
  EXPECT_EQ(std::distance(fs::directory_iterator(out.path()), fs::directory_iterator()), 1);
  // Default: DIR/replay.html.
  ASSERT_EQ(RunCli({"view", *dir_ / "run"}).exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir_->path() / "run" / "replay.html"));
}

TEST_F(ViewCli, BadInputIsExit2AndWritesNothing) {
  TempDir out;
  const std::string missing = out / "nothing";
  CliResult r = RunCli({"view", missing, "--out", out / "r.html"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "handy: error: " + missing + ": expected a run or study folder, got no such folder\n");
  r = RunCli({"view", out.path().string(), "--out", out / "r.html"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected a run folder (timeseries.csv"), std::string::npos) << r.err;
  r = RunCli({"view", *dir_ / "run", "--out", out / "r.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out: expected a FILE.html, got"), std::string::npos) << r.err;
  r = RunCli({"view", *dir_ / "run", "--out", out / "no/r.html"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the folder " + out / "no" + " does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(out.path()), fs::directory_iterator()), 0);
}

TEST_F(ViewCli, WithoutTheViewerPageSaysWhatIsMissing) {
  TempDir out;
  ::setenv("HANDY_VIEWER_PAGE", (out / "absent.html").c_str(), 1);
  const CliResult r = RunCli({"view", *dir_ / "run", "--out", out / "r.html"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the viewer page (handy-viewer.html) is not built"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(out / "absent.html"), std::string::npos);
  EXPECT_NE(r.err.find("Node.js"), std::string::npos);
  EXPECT_NE(r.err.find("npm ci --prefix viewer"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "r.html"));
}

}  // namespace
}  // namespace handy
