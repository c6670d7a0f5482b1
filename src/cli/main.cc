// instructflow: the command-line front end. Each subcommand lives in its own file and
// registers itself through commands.h.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"instructflow: natural-language goals to verified robot programs"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "instructflow 0.1.0");
  for (const auto& command : ifl::cli::Commands()) command.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (const auto& command : ifl::cli::Commands()) {
    if (app.got_subcommand(command.name)) return command.run();
  }
  return 0;
}
