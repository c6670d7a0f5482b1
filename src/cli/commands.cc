#include "cli/commands.h"

#include <fmt/core.h>

#include <cstdio>

namespace ifl::cli {

// Command factories, one per file (command_<name>.cc).
Command SceneCommand();
Command CheckCommand();
Command RunCommand();
Command DemoCommand();

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {SceneCommand(), CheckCommand(), RunCommand(),
                                                DemoCommand()};
  return commands;
}

int Fail(const std::string& message) {
  fmt::print(stderr, "instructflow: error: {}\n", message);
  return 2;
}

}  // namespace ifl::cli
