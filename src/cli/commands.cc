#include "cli/commands.h"

#include <fmt/core.h>

#include <cstdio>

namespace ifl::cli {

// Command factories, one per file (command_<name>.cc).
Command SceneCommand();
Command CheckCommand();
Command BenchCommand();
Command ReportCommand();

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {SceneCommand(), CheckCommand(), BenchCommand(),
                                                ReportCommand()};
  return commands;
}

int Fail(const std::string& message) {
  fmt::print(stderr, "instructflow: error: {}\n", message);
  return 2;
}

}  // namespace ifl::cli
