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

std::string FindScript(const std::string& name, const char* env_var) {
  if (const char* env = std::getenv(env_var); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
         dir = dir.parent_path()) {
      candidates.push_back(dir / "scripts" / name);
      if (candidates.size() >= 4) break;
    }
  }
  candidates.push_back(fs::current_path(ec) / "scripts" / name);
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.string();
  return "";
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
