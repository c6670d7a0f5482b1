// The subcommand table of the instructflow binary. A command file defines its options in
// `add` (capturing them in file-local state) and does its work in `run`, returning the exit
// code. Errors are printed as one line on stderr with a non-zero exit.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace ifl::cli {

struct Command {
  std::string name;
  std::function<void(CLI::App&)> add;
  std::function<int()> run;
};

// Every command, in the order `--help` lists them.
const std::vector<Command>& Commands();

// Prints "instructflow: error: <message>" to stderr and returns the exit code 2.
int Fail(const std::string& message);

// The program version (--version, and the configuration a results store records).
inline constexpr const char* kInstructflowVersion = "0.1.0";

}  // namespace ifl::cli
