// Subcommand registration for the handy CLI. Each command lives in its own app/cmd_*.cc and
// defines one `void Register<Name>Command(CommandSet&)` in namespace handy::cli; adding a
// command is adding its <Name> to the HANDY_COMMANDS list in main.cc. Commands keep
// their logic in the library (src/io) and only translate options and print.
//
//   void RegisterRunCommand(CommandSet& commands) {
//     auto opt = std::make_shared<RunOptions>();
//     CLI::App* cmd = commands.Add("run", "Simulate a scenario ...", [opt] { return Run(*opt); });
//     cmd->add_option("scenario", opt->scenario, "...")->required();
//   }
//
// An action returns the exit code. Exceptions it lets through are reported by main as
// "handy: error: ..." with exit code kExitBadInput for io::InputError, handy::ConfigError and
// CLI parse errors, and kExitFailure for anything else.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace handy::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    ///< I/O or unexpected error
inline constexpr int kExitBadInput = 2;   ///< bad file, key, value or option
inline constexpr int kExitRunFailed = 3;  ///< the simulation stopped on numerical trouble

/// The action of a subcommand, run after parsing; returns the exit code.
using CommandAction = std::function<int()>;

class CommandSet {
 public:
  explicit CommandSet(CLI::App& app) : app_(app) {}
  /// Adds a subcommand; its footer should hold an example.
  CLI::App* Add(const std::string& name, const std::string& description, CommandAction action) {
    CLI::App* sub = app_.add_subcommand(name, description);
    commands_.emplace_back(sub, std::move(action));
    return sub;
  }
  /// Runs the action of the subcommand that was parsed.
  int RunParsed() const {
    for (const auto& [sub, action] : commands_)
      if (sub->parsed()) return action();
    return kExitBadInput;
  }

 private:
  CLI::App& app_;
  std::vector<std::pair<CLI::App*, CommandAction>> commands_;
};

/// The folders that hold handy's data (vehicles/, scenarios/, studies/, scripts/), in the order
/// they are searched (docs/install.md, "Finding data"): $HANDY_DATA_DIR when set; the installed
/// PREFIX/share/handy beside PREFIX/bin/handy; the source tree above the executable (a build
/// folder sits one to three levels below the repository). Only folders that exist.
std::vector<std::string> DataFolders();
/// The file a command opens for `given`, a path on its command line: `given` itself when it
/// exists; else, for a bare name (no '/'), <folder>/<kind>/<given> or <given>.yaml in the first
/// data folder that has it; else `given` unchanged, so that the loader's error names it.
std::string ResolveDataFile(const std::string& given, const std::string& kind);
/// A CLI11 transform that applies ResolveDataFile(value, kind) to an option's value; a bare name
/// found nowhere is a parse error (exit 2) that lists the folders searched.
CLI::Validator DataFile(const std::string& kind);
/// scripts/<name> (a plotting script): $<env_var> when set, else <folder>/scripts/<name> in the
/// first data folder that has it, else under the current folder; empty when not found.
std::string FindScript(const std::string& name, const char* env_var);
/// The Python with numpy and matplotlib: $HANDY_PYTHON, else Debian's /usr/bin/python3.
std::string PythonInterpreter();
/// Runs PYTHON SCRIPT OUT_DIR (no shell: paths with spaces or quotes are safe); its file list
/// on stdout goes to /dev/null, its errors to our stderr. Returns its exit status.
int RunPlotScript(const std::string& python, const std::string& script, const std::string& out_dir);
/// Draws a command's figures: FindScript(name, env_var) run by RunPlotScript on `out_dir`. False,
/// with the error printed, when the script is not found ("...; " + `missing`) or fails (its exit
/// status and path, then `failed`).
bool DrawFigures(const std::string& name, const char* env_var, const std::string& out_dir,
                 const std::string& missing, const std::string& failed);

/// The end of `handy sweep` and `handy merge`: prints where the tables of the sweep folder `out`
/// are and, unless `no_plots`, draws its figure (scripts/plot_sweep.py). The exit code.
int PrintSweepOutputs(const std::filesystem::path& out, bool no_plots);

/// Refuses an empty value ("--out ''" would otherwise silently mean the default).
inline CLI::Validator NonEmpty(const std::string& what) {
  return CLI::Validator(
      [what](std::string& value) {
        return value.empty() ? "expected " + what + ", got an empty text" : std::string();
      },
      "");
}

/// Refuses a number that is negative, NaN or infinite (CLI11's NonNegativeNumber lets NaN through).
inline CLI::Validator NonNegativeFinite(const std::string& what) {
  return CLI::Validator(
      [what](std::string& value) {
        double x = 0.0;
        const bool number = CLI::detail::lexical_cast(value, x);
        return number && std::isfinite(x) && x >= 0.0
                   ? std::string()
                   : "expected " + what + " >= 0, got '" + value + "'";
      },
      "");
}

/// Prints "handy: error: MESSAGE" to stderr.
void PrintError(const std::string& message);

/// Parses a `--point ex,ey,ez` option (commas, spaces or brackets) into E [m]; throws
/// io::InputError naming --point when it is not three finite numbers.
Eigen::Vector3d ParsePointOption(const std::string& text);

}  // namespace handy::cli
