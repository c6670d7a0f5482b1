#include "program/process_memory.h"

#include <fmt/format.h>

#include <fstream>
#include <string>

namespace ifl::program {

std::uint64_t ResidentBytesOf(pid_t pid) {
  if (pid <= 0) return 0;
  std::ifstream status(fmt::format("/proc/{}/status", pid));
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      std::uint64_t kb = 0;
      status >> kb;
      return kb * 1024;
    }
    std::string rest;
    std::getline(status, rest);
  }
  return 0;
}

}  // namespace ifl::program
