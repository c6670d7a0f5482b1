#include "cli/commands.h"

#include <fmt/core.h>

#include <cstdio>

namespace ifl::cli {

// Command factories, one per file (command_<name>.cc).
Command SceneCommand();   // command_scene.cc
Command CheckCommand();   // command_check.cc
Command SolveCommand();   // command_solve.cc
Command RunCommand();     // command_run.cc
Command DemoCommand();    // command_demo.cc
Command BenchCommand();   // command_bench.cc
Command ReportCommand();  // command_report.cc
Command LlmCommand();     // command_llm.cc
Command TasksCommand();   // command_tasks.cc
Command RenderCommand();  // command_render.cc

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      SceneCommand(), CheckCommand(), SolveCommand(), RunCommand(),
      DemoCommand(),  BenchCommand(), ReportCommand(), LlmCommand(), TasksCommand(), RenderCommand(),
  };
  return commands;
}

int Fail(const std::string& message) {
  fmt::print(stderr, "instructflow: error: {}\n", message);
  return 2;
}

}  // namespace ifl::cli
