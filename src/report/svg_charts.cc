#include "report/svg_charts.h"

#include <fmt/format.h>

#include <algorithm>

#include "report/html_text.h"

namespace ifl::report {

namespace {

constexpr int kChartWidth = 720;
constexpr int kLabelWidth = 430;

std::string Cut(const std::string& s, std::size_t chars) {
  if (s.size() <= chars) return s;
  std::size_t end = chars;
  while (end > 0 && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80) --end;
  return s.substr(0, end) + "…";
}

}  // namespace

std::string BarChart(const std::vector<Bar>& bars, const std::string& colour) {
  if (bars.empty()) return {};
  const int row = 22;
  const int height = row * int(bars.size()) + 4;
  double top = 0;
  for (const Bar& b : bars) top = std::max(top, b.value);
  std::string svg = fmt::format(
      "<svg class=\"bars\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\">\n",
      kChartWidth, height);
  const int bar_space = kChartWidth - kLabelWidth - 60;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int y = 2 + row * int(i);
    const double w = top > 0 ? bars[i].value / top * bar_space : 0;
    svg += fmt::format(
        "<g><title>{0}: {1}</title><text x=\"{2}\" y=\"{3}\" text-anchor=\"end\" "
        "font-size=\"12\">{4}</text><rect x=\"{5}\" y=\"{6}\" width=\"{7:.1f}\" height=\"{8}\" "
        "fill=\"{9}\"/><text x=\"{10:.1f}\" y=\"{3}\" font-size=\"12\">{1}</text></g>\n",
        HtmlEscape(bars[i].label), ShortNumber(bars[i].value, 6), kLabelWidth - 6, y + 15,
        HtmlEscape(Cut(bars[i].label, 64)), kLabelWidth, y + 3, std::max(w, 1.0), row - 6, colour,
        kLabelWidth + std::max(w, 1.0) + 4);
  }
  return svg + "</svg>\n";
}

std::string RangeChart(const std::vector<ParameterRange>& parameters) {
  std::string out;
  for (const ParameterRange& p : parameters) {
    if (!p.failing && !p.passing) continue;
    double lo = 0, hi = 0;
    bool first = true;
    for (const auto& s : {p.failing, p.passing}) {
      if (!s) continue;
      lo = first ? s->min : std::min(lo, s->min);
      hi = first ? s->max : std::max(hi, s->max);
      first = false;
    }
    if (hi <= lo) hi = lo + 1e-9;
    const int left = 160, width = kChartWidth - left - 20;
    const auto x = [&](double v) { return left + (v - lo) / (hi - lo) * width; };
    std::string svg = fmt::format(
        "<svg class=\"ranges\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" "
        "height=\"74\" viewBox=\"0 0 {0} 74\" role=\"img\">\n<text x=\"4\" y=\"14\" "
        "font-size=\"13\" font-weight=\"bold\">{1}</text>\n",
        kChartWidth, HtmlEscape(p.name));
    int y = 22;
    for (const auto& [spread, label, colour] : {std::tuple{p.failing, "failing", "#d62728"},
                                                std::tuple{p.passing, "passing", "#2ca02c"}}) {
      if (spread) {
        svg += fmt::format(
            "<g><title>{0} samples: {1} (min {2}, median {3}, max {4})</title>"
            "<text x=\"{5}\" y=\"{6}\" text-anchor=\"end\" font-size=\"12\">{0} ({1})</text>"
            "<line x1=\"{7:.1f}\" x2=\"{8:.1f}\" y1=\"{9}\" y2=\"{9}\" stroke=\"{10}\" "
            "stroke-width=\"2\"/><rect x=\"{11:.1f}\" y=\"{12}\" width=\"{13:.1f}\" height=\"12\" "
            "fill=\"{10}\" fill-opacity=\"0.55\" stroke=\"{10}\"/><line x1=\"{14:.1f}\" "
            "x2=\"{14:.1f}\" y1=\"{12}\" y2=\"{15}\" stroke=\"black\" stroke-width=\"2\"/></g>\n",
            label, spread->count, ShortNumber(spread->min), ShortNumber(spread->q50),
            ShortNumber(spread->max), left - 8, y + 10, x(spread->min), x(spread->max), y + 6,
            colour, x(spread->q25), y, std::max(1.0, x(spread->q75) - x(spread->q25)),
            x(spread->q50), y + 12);
      } else {
        svg += fmt::format(
            "<text x=\"{0}\" y=\"{1}\" text-anchor=\"end\" font-size=\"12\">{2} (0)</text>\n",
            left - 8, y + 10, label);
      }
      y += 20;
    }
    svg += fmt::format(
        "<text x=\"{0}\" y=\"70\" font-size=\"11\">{1}</text><text x=\"{2}\" y=\"70\" "
        "font-size=\"11\" text-anchor=\"end\">{3}</text>\n</svg>\n",
        left, ShortNumber(lo, 4), left + width, ShortNumber(hi, 4));
    out += svg;
  }
  return out;
}

}  // namespace ifl::report
