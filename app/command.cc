// Helpers shared by the subcommands.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <vector>

#include "command.h"
#include "handy/io/input_error.h"

namespace handy::cli {

namespace fs = std::filesystem;

namespace {

// The folder of the running executable; empty when /proc/self/exe cannot be read.
fs::path ExecutableFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

bool IsFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::vector<std::string> DataFolders() {
  std::vector<std::string> folders;
  if (const char* env = std::getenv("HANDY_DATA_DIR"); env && *env && IsFolder(env))
    folders.emplace_back(env);
  const fs::path bin = ExecutableFolder();
  if (bin.empty()) return folders;
  // Installed: PREFIX/bin/handy and PREFIX/share/handy (HANDY_DATA_FROM_BIN, set by CMake).
  if (const fs::path installed = (bin / HANDY_DATA_FROM_BIN).lexically_normal();
      IsFolder(installed))
    folders.push_back(installed.string());
  // A build tree: the repository one to three levels above the executable.
  int levels = 0;
  for (fs::path dir = bin; !dir.empty() && dir != dir.root_path() && levels < 4;
       dir = dir.parent_path(), ++levels) {
    if (IsFolder(dir / "scenarios") && IsFolder(dir / "scripts")) {
      folders.push_back(dir.string());
      break;
    }
  }
  return folders;
}

std::string ResolveDataFile(const std::string& given, const std::string& kind) {
  std::error_code ec;
  if (given.empty() || fs::exists(given, ec) || given.find('/') != std::string::npos) return given;
  for (const std::string& folder : DataFolders()) {
    for (const std::string& name : {given, given + ".yaml"}) {
      const fs::path candidate = fs::path(folder) / kind / name;
      if (IsFile(candidate)) return candidate.string();
    }
  }
  return given;
}

CLI::Validator DataFile(const std::string& kind) {
  return CLI::Validator(
      [kind](std::string& value) {
        const std::string given = value;
        value = ResolveDataFile(given, kind);
        std::error_code ec;
        if (value != given || given.find('/') != std::string::npos || fs::exists(given, ec))
          return std::string();
        // A bare name found nowhere: say where it was looked for.
        std::string where;
        for (const std::string& folder : DataFolders())
          where += (where.empty() ? "" : ", ") + (fs::path(folder) / kind).string();
        return given + ": no such file, nor " + kind + "/" + given + "[.yaml] in " +
               (where.empty() ? std::string("any data folder (set HANDY_DATA_DIR)") : where);
      },
      "", "data file lookup");
}

std::string FindScript(const std::string& name, const char* env_var) {
  if (const char* env = std::getenv(env_var); env && *env) return env;
  for (const std::string& folder : DataFolders()) {
    const fs::path candidate = fs::path(folder) / "scripts" / name;
    if (IsFile(candidate)) return candidate.string();
  }
  std::error_code ec;
  const fs::path local = fs::current_path(ec) / "scripts" / name;
  return !ec && IsFile(local) ? local.string() : "";
}

std::string PythonInterpreter() {
  if (const char* env = std::getenv("HANDY_PYTHON"); env && *env) return env;
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int RunPlotScript(const std::string& python, const std::string& script,
                  const std::string& out_dir) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(127);
    const std::string& out_text = out_dir;
    ::execl(python.c_str(), python.c_str(), script.c_str(), out_text.c_str(),
            static_cast<char*>(nullptr));
    ::execlp(python.c_str(), python.c_str(), script.c_str(), out_text.c_str(),
             static_cast<char*>(nullptr));
    std::fprintf(stderr, "handy: error: cannot start %s\n", python.c_str());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool DrawFigures(const std::string& name, const char* env_var, const std::string& out_dir,
                 const std::string& missing, const std::string& failed) {
  const std::string script = FindScript(name, env_var);
  if (script.empty()) {
    PrintError("scripts/" + name + " not found (set " + env_var + "); " + missing);
    return false;
  }
  const int plot = RunPlotScript(PythonInterpreter(), script, out_dir);
  if (plot != 0) {
    PrintError("the plotting script failed (exit " + std::to_string(plot) + "): " + script +
               failed);
    return false;
  }
  return true;
}

int PrintSweepOutputs(const std::filesystem::path& out, bool no_plots) {
  std::printf("table: %s, %s and %s\n", (out / "runs.csv").c_str(), (out / "summary.md").c_str(),
              (out / "summary.json").c_str());
  if (!no_plots) {
    if (!DrawFigures("plot_sweep.py", "HANDY_SWEEP_PLOT_SCRIPT", out.string(), "no figure",
                     "; the tables are written, rerun it or use --no-plots")) {
      return kExitFailure;
    }
    std::printf("figure: %s (PNG and PDF)\n", (out / "figures" / "sweep.png").c_str());
  }
  return kExitOk;
}

Eigen::Vector3d ParsePointOption(const std::string& text) {
  std::string t = text;
  for (char& ch : t)
    if (ch == ',' || ch == '[' || ch == ']') ch = ' ';
  std::istringstream in(t);
  Eigen::Vector3d E;
  for (int i = 0; i < 3; ++i) {
    if (!(in >> E(i))) {
      throw io::InputError("--point", "",
                           "expected three numbers ex,ey,ez [m], got '" + text + "'");
    }
  }
  std::string rest;
  if (in >> rest || !E.allFinite()) {
    throw io::InputError("--point", "",
                         "expected three finite numbers ex,ey,ez [m], got '" + text + "'");
  }
  return E;
}

}  // namespace handy::cli
