// handy: the command-line program. Each subcommand is app/cmd_<name>.cc defining
// Register<Name>Command (command.h); HANDY_COMMANDS lists them, one entry per command.
#include <cstdio>
#include <exception>
#include <string>

#include "command.h"
#include "handy/common/error.h"
#include "handy/common/version.h"
#include "handy/io/input_error.h"
#include "handy/io/yaml_reader.h"

// The subcommands, in the order `handy --help` lists them. Adding a command is one line
// `  X(Name) \` above the closing comment, for app/cmd_<name>.cc's Register<Name>Command.
#define HANDY_COMMANDS(X) \
  X(Run)                  \
  X(Matrix)               \
  X(Compare)              \
  X(Sweep)                \
  X(Merge)                \
  X(TrackingPoint)        \
  X(View)                 \
  X(Solutions)            \
  X(Check)                \
  /* end of the command list */

namespace handy::cli {
#define HANDY_DECLARE_COMMAND(Name) void Register##Name##Command(CommandSet& commands);
HANDY_COMMANDS(HANDY_DECLARE_COMMAND)
#undef HANDY_DECLARE_COMMAND

void PrintError(const std::string& message) {
  std::fprintf(stderr, "handy: error: %s\n", message.c_str());
}
}  // namespace handy::cli

int main(int argc, char** argv) {
  using namespace handy::cli;
  CLI::App app{
      "handy: model-based kinematic guidance (the Handy matrix) for underactuated AUVs.\n"
      "Simulates scenario files and inspects the Handy matrix H (Degorre et al.)."};
  app.set_version_flag("--version", std::string("handy ") + handy::kVersion);
  app.require_subcommand(1);
  app.footer("Run 'handy COMMAND --help' for a command's options and an example.");
  CommandSet commands(app);
#define HANDY_REGISTER_COMMAND(Name) Register##Name##Command(commands);
  HANDY_COMMANDS(HANDY_REGISTER_COMMAND)
#undef HANDY_REGISTER_COMMAND

  // A first word that is neither an option nor a command: say so (CLI11 would report "a
  // subcommand is required").
  if (argc > 1) {
    const std::string first = argv[1];
    const std::string name = first.substr(0, first.find('='));  // --opt=value
    bool known = app.get_option_no_throw(name) != nullptr;      // --help, and any option of handy's
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->check_name(first);
    if (!known) {
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({}))
        names += (names.empty() ? "" : ", ") + sub->get_name();
      PrintError((first.rfind('-', 0) == 0 ? "unknown option " : "unknown command ") +
                 handy::io::QuotedText(first) + " (commands: " + names + "; see 'handy --help')");
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    PrintError(std::string(e.what()) + " (see 'handy --help')");
    return kExitBadInput;
  }
  try {
    return commands.RunParsed();
  } catch (const handy::io::InputError& e) {
    PrintError(e.what());
    return kExitBadInput;
  } catch (const handy::ConfigError& e) {
    PrintError(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    PrintError(e.what());
    return kExitFailure;
  }
}
