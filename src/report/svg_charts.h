// Small inline SVG charts of the HTML episode report: horizontal bars (how often each
// violation mode occurred among the CCSP samples) and ranges (where a parameter's failing and
// passing samples lay: min-max line, 25-75 % box, median tick).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ifl::report {

struct Bar {
  std::string label;
  double value = 0;
};

// Bars scaled to the largest value, each labelled with its text and value.
std::string BarChart(const std::vector<Bar>& bars, const std::string& colour = "#d62728");

struct Spread {
  double min = 0, q25 = 0, q50 = 0, q75 = 0, max = 0;
  long count = 0;
};

struct ParameterRange {
  std::string name;
  std::optional<Spread> failing, passing;
};

// One panel per parameter: the failing spread (red) above the passing spread (green), on a
// common axis from the smallest to the largest sample.
std::string RangeChart(const std::vector<ParameterRange>& parameters);

}  // namespace ifl::report
