// handy view: the 3-D replay of a run folder or of every run of a study folder, as one
// self-contained HTML file (docs/viewer.md). The data is read and packed by src/io/replay.cc;
// the page (three.js scene, controls, plots) is the viewer bundle built from viewer/ by the
// CMake build when Node.js is present. This file finds the bundle, writes the file and opens it.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "handy/io/input_error.h"
#include "handy/io/replay.h"

namespace handy::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTemplateName = "handy-viewer.html";

struct ViewOptions {
  std::string dir;
  std::string out;
  bool open = false;
};

/// Where the viewer page may be: $HANDY_VIEWER_PAGE, beside the executable in a build tree
/// (BUILD/viewer/), or in an installed tree (PREFIX/share/handy/viewer/ beside PREFIX/bin/).
std::vector<fs::path> TemplateCandidates() {
  std::vector<fs::path> c;
  if (const char* env = std::getenv("HANDY_VIEWER_PAGE"); env && *env) return {fs::path(env)};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    c.push_back(exe.parent_path() / "viewer" / kTemplateName);
    c.push_back(exe.parent_path().parent_path() / "share" / "handy" / "viewer" / kTemplateName);
  }
  return c;
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes beside the target and renames, so that a failure leaves no half-written page.
void WriteAtomically(const fs::path& file, const std::string& text) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw io::InputError("--out", "", fmt::format("the folder {} does not exist", dir.string()));
  const fs::path tmp = dir / fmt::format(".{}.partial-{}", file.filename().string(), ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + file.string());
  }
}

/// xdg-open FILE, without a shell and without waiting for the browser.
void OpenInBrowser(const fs::path& file) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(127);
    ::execlp("xdg-open", "xdg-open", file.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    PrintError(fmt::format("could not open a browser (xdg-open); open {} in one", file.string()));
  }
}

int View(const ViewOptions& o) {
  // The input first: a bad folder is exit 2 whether or not the viewer is built.
  const io::Replay replay = io::LoadReplay(o.dir);
  fs::path out = o.out.empty() ? fs::path(o.dir) / "replay.html" : fs::path(o.out);
  if (out.extension() != ".html")
    throw io::InputError("--out", "", fmt::format("expected a FILE.html, got '{}'", o.out));

  const std::vector<fs::path> candidates = TemplateCandidates();
  std::string page;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      page = ReadText(c);
      break;
    }
  }
  if (page.empty()) {
    std::string looked;
    for (const fs::path& c : candidates) looked += "\n  " + c.string();
    PrintError(
        "the viewer page (" + std::string(kTemplateName) + ") is not built; looked in:" + looked +
        "\nIt is built by the CMake build when Node.js and the viewer's npm packages are present:"
        "\n  apt-get install nodejs npm   (Node.js 18 or later)"
        "\n  npm ci --prefix viewer       (three.js, uPlot, esbuild; from the repository root)"
        "\n  cmake -S . -B build && cmake --build build"
        "\nor set HANDY_VIEWER_PAGE to a built " +
        std::string(kTemplateName) + ".");
    return kExitFailure;
  }
  const std::string html = io::ReplayHtml(page, replay);
  WriteAtomically(out, html);
  size_t samples = 0;
  for (const auto& r : replay.runs) samples += r.samples();
  std::printf("replay: %s (%zu run%s, %zu samples, %.1f MB)\n", out.c_str(), replay.runs.size(),
              replay.runs.size() == 1 ? "" : "s", samples, double(html.size()) / 1e6);
  if (o.open) OpenInBrowser(out);
  return kExitOk;
}

}  // namespace

void RegisterViewCommand(CommandSet& commands) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = commands.Add(
      "view",
      "Write a 3-D replay of a run folder (handy run) or of every run of a study folder (handy "
      "compare) as one self-contained HTML file that opens offline in any browser.",
      [o] { return View(*o); });
  cmd->add_option("dir", o->dir, "run or study folder")->required();
  cmd->add_option("--out,-o", o->out, "the HTML file to write (default DIR/replay.html)");
  cmd->add_flag("--open", o->open, "open the file in the default browser (xdg-open)");
  cmd->footer(
      "Example:\n"
      "  handy compare studies/paper.yaml --out out/paper --force\n"
      "  handy view out/paper --out out/paper/replay.html --open\n"
      "Exit codes: 0 written, 1 the viewer page is not built or the file cannot be written, 2 "
      "bad input (nothing written).");
}

}  // namespace handy::cli
