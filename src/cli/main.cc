// instructflow: the command-line front end. Each subcommand lives in its own file and
// registers itself through commands.h.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/numeric_options.h"

int main(int argc, char** argv) {
  CLI::App app{"instructflow: natural-language goals to verified robot programs"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("instructflow ") + ifl::cli::kInstructflowVersion);
  for (const auto& command : ifl::cli::Commands()) command.add(app);
  ifl::cli::AddNumericChecks(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0 with their text; every other parse error is bad input:
    // one line and exit 2, like the commands' own errors.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string message = e.what();
    for (char& c : message) {
      if (c == '\n') c = ' ';
    }
    return ifl::cli::Fail(message + " (see --help)");
  }
  for (const auto& command : ifl::cli::Commands()) {
    if (app.got_subcommand(command.name)) return command.run();
  }
  return 0;
}
