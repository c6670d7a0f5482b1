#include "eval/progress_bar.h"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>

namespace ifl::eval {

namespace {

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string FormatDuration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

std::string RenderProgress(const ProgressCounts& c, double elapsed_seconds, int width) {
  const int finished = c.done + c.errors;
  const int filled = c.total > 0 ? finished * width / c.total : width;
  std::string line = "[" + std::string(filled, '#') + std::string(width - filled, '-') + "]";
  line += fmt::format(" {}/{}", finished, c.total);
  if (c.done > 0) {
    line += fmt::format("  success {}/{} ({:.0f}%)", c.success, c.done, 100.0 * c.success / c.done);
  } else {
    line += "  success 0/0";
  }
  for (const auto& [method, sd] : c.per_method) {
    line += fmt::format("  {} {}/{}", method, sd.first, sd.second);
  }
  line += fmt::format("  errors {}  elapsed {}", c.errors, FormatDuration(elapsed_seconds));
  if (finished == 0) {
    line += "  ETA --";
  } else if (finished < c.total) {
    line += "  ETA " + FormatDuration(elapsed_seconds / finished * (c.total - finished));
  } else {
    line += "  done";
  }
  return line;
}

ProgressBar::ProgressBar(std::FILE* out, int total)
    : out_(out), tty_(out && isatty(fileno(out))), start_(NowSeconds()) {
  counts_.total = total;
}

void ProgressBar::Finished(const std::string& method, bool success) {
  std::lock_guard lock(mutex_);
  ++counts_.done;
  auto& sd = counts_.per_method[method];
  ++sd.second;
  if (success) {
    ++counts_.success;
    ++sd.first;
  }
  Draw();
}

void ProgressBar::Failed() {
  std::lock_guard lock(mutex_);
  ++counts_.errors;
  Draw();
}

void ProgressBar::Close() {
  std::lock_guard lock(mutex_);
  if (!out_) return;
  if (tty_) {
    Draw();
    std::fputc('\n', out_);
  }
  std::fflush(out_);
}

ProgressCounts ProgressBar::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

void ProgressBar::Draw() {
  if (!out_) return;
  const std::string line = RenderProgress(counts_, NowSeconds() - start_);
  if (tty_) {
    fmt::print(out_, "\r\x1b[2K{}", line);
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
}

}  // namespace ifl::eval
