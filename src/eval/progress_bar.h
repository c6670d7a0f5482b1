// The benchmark progress line: a bar, done/total, running success counts (overall and per
// method), errors and the ETA. Rendering is a pure function of the counts and the elapsed
// time, so it is testable; `ProgressBar` keeps the counts and redraws on a stream.
#pragma once

#include <cstdio>
#include <map>
#include <mutex>
#include <string>

namespace ifl::eval {

struct ProgressCounts {
  int total = 0;    // episodes to run in this invocation (finished ones excluded)
  int done = 0;     // finished and stored
  int success = 0;  // of done
  int errors = 0;   // episodes whose run failed (not stored; a resume retries them)
  std::map<std::string, std::pair<int, int>> per_method;  // method -> (successes, done)
};

// "[########----------------]  12/40  success 9/12 (75%)  instructflow 5/6 proc3s 4/6
//  errors 0  elapsed 1m05s  ETA 3m02s". The ETA is elapsed/finished × remaining.
std::string RenderProgress(const ProgressCounts& counts, double elapsed_seconds, int width = 24);

// "3m02s", "1h04m", "45s".
std::string FormatDuration(double seconds);

class ProgressBar {
 public:
  // `out` may be null (silent). On a terminal the line is redrawn in place; otherwise one
  // line is printed per finished episode.
  ProgressBar(std::FILE* out, int total);
  void Finished(const std::string& method, bool success);
  void Failed();
  // Prints the final line and a newline.
  void Close();
  ProgressCounts counts() const;

 private:
  void Draw();  // with mutex_ held

  std::FILE* out_;
  bool tty_;
  double start_;
  mutable std::mutex mutex_;
  ProgressCounts counts_;
};

}  // namespace ifl::eval
