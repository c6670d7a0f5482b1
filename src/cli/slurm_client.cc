#include "cli/slurm_client.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <sstream>

#include "cli/subprocess.h"

namespace ifl::cli::slurm {

namespace {

std::string Trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string_view::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(begin, end - begin + 1));
}

// The last line of a command's stderr (its error message), or a fallback.
std::string Reason(const ProgramOutput& output) {
  std::string text = Trim(output.err);
  if (text.empty()) text = Trim(output.out);
  if (const auto nl = text.rfind('\n'); nl != std::string::npos) text = text.substr(nl + 1);
  if (text.empty()) text = fmt::format("exit status {}", output.exit_code);
  return text;
}

Result<ProgramOutput> RunSlurmCommand(const std::vector<std::string>& argv) {
  auto output = RunProgram(argv);
  if (!output && output.error().code == ErrorCode::kNotFound) {
    return MakeError(ErrorCode::kNotFound,
                     fmt::format("{} not found on PATH (Slurm's client commands are needed: "
                                 "Debian's slurm-client or slurm-wlm)",
                                 argv[0]));
  }
  return output;
}

}  // namespace

Result<std::string> Submit(const std::vector<std::string>& args,
                           const std::filesystem::path& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(script.string());
  IFL_ASSIGN_OR_RETURN(auto output, RunSlurmCommand(argv));
  if (output.exit_code != 0) {
    return MakeError(ErrorCode::kUnavailable, fmt::format("sbatch: {}", Reason(output)));
  }
  // "12" or "12;cluster".
  std::string id = Trim(output.out);
  if (const auto nl = id.rfind('\n'); nl != std::string::npos) id = id.substr(nl + 1);
  id = id.substr(0, id.find(';'));
  if (id.empty() ||
      !std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return MakeError(ErrorCode::kUnavailable,
                     fmt::format("sbatch printed no job id: '{}'", Trim(output.out)));
  }
  return id;
}

Result<std::vector<QueuedJob>> Queue() {
  IFL_ASSIGN_OR_RETURN(auto output, RunSlurmCommand({"squeue", "--noheader", "--array",
                                                     "--states=all", "--format=%F|%K|%T"}));
  if (output.exit_code != 0) {
    return MakeError(ErrorCode::kUnavailable, fmt::format("squeue: {}", Reason(output)));
  }
  std::vector<QueuedJob> jobs;
  std::istringstream lines(output.out);
  for (std::string line; std::getline(lines, line);) {
    line = Trim(line);
    if (line.empty()) continue;
    const auto a = line.find('|');
    const auto b = a == std::string::npos ? a : line.find('|', a + 1);
    if (b == std::string::npos) {
      return MakeError(ErrorCode::kParse, fmt::format("squeue: unexpected line '{}'", line));
    }
    QueuedJob job{line.substr(0, a), -1, line.substr(b + 1)};
    const std::string task = line.substr(a + 1, b - a - 1);
    int value = 0;
    const auto [end, ec] = std::from_chars(task.data(), task.data() + task.size(), value);
    if (ec == std::errc() && end == task.data() + task.size()) job.task = value;
    jobs.push_back(std::move(job));
  }
  return jobs;
}

bool IsRunning(std::string_view state) {
  static constexpr std::array<std::string_view, 5> kRunning = {
      "RUNNING", "CONFIGURING", "COMPLETING", "SIGNALING", "STAGE_OUT"};
  return std::find(kRunning.begin(), kRunning.end(), state) != kRunning.end();
}

bool IsActive(std::string_view state) {
  static constexpr std::array<std::string_view, 7> kWaiting = {
      "PENDING", "REQUEUED", "REQUEUE_FED", "REQUEUE_HOLD", "RESIZING", "SUSPENDED", "STOPPED"};
  return IsRunning(state) || std::find(kWaiting.begin(), kWaiting.end(), state) != kWaiting.end();
}

std::string ArrayList(const std::vector<int>& tasks) {
  std::vector<int> sorted = tasks;
  std::sort(sorted.begin(), sorted.end());
  std::string list;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
    if (!list.empty()) list += ',';
    list += j == i ? fmt::format("{}", sorted[i]) : fmt::format("{}-{}", sorted[i], sorted[j]);
    i = j + 1;
  }
  return list;
}

}  // namespace ifl::cli::slurm
