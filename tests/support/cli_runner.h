// Test helper: runs the built instructflow binary (found through IFL_BUILD_DIR, which
// ifl_add_test sets) with a command line, capturing exit code, stdout and stderr.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ifl::testing_support {

struct RunResult {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A per-process scratch directory named after `tag`.
inline std::filesystem::path ScratchDir(const std::string& tag) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ifl_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `instructflow <args>` through the shell; `scratch` holds the captured output files.
inline RunResult RunCli(const std::string& args, const std::filesystem::path& scratch) {
  const char* build = std::getenv("IFL_BUILD_DIR");
  EXPECT_NE(build, nullptr) << "IFL_BUILD_DIR is not set";
  const auto binary = std::filesystem::path(build ? build : "build") / "src" / "cli" / "instructflow";
  std::filesystem::create_directories(scratch);
  const auto out = scratch / "stdout.txt";
  const auto err = scratch / "stderr.txt";
  const std::string command =
      binary.string() + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

// One line on stderr starting with the error prefix, nothing on stdout, and exit code 2.
inline void ExpectOneLineError(const RunResult& r, const std::string& fragment) {
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, ::testing::StartsWith("instructflow: error: "));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr(fragment));
  EXPECT_EQ(r.out, "");
}

}  // namespace ifl::testing_support
