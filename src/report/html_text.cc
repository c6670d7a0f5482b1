#include "report/html_text.h"

#include <fmt/format.h>

namespace ifl::report {

std::string HtmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* const kReportStyle = R"css(
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 0 auto;
       max-width: 1100px; padding: 1em 1.5em 4em; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { border-bottom: 2px solid #ddd; padding-bottom: 0.2em; margin-top: 1.8em; }
h3 { margin: 1.2em 0 0.4em; font-size: 1.1em; }
.goal { font-size: 1.15em; background: #f4f6fa; padding: 0.6em 0.9em; border-left: 4px solid #4e79a7; }
table { border-collapse: collapse; margin: 0.4em 0; font-size: 0.92em; }
td, th { border: 1px solid #ddd; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
th { background: #f4f4f4; }
pre { background: #f8f8f8; border: 1px solid #e4e4e4; padding: 0.6em; overflow-x: auto;
      font-size: 0.85em; white-space: pre-wrap; word-break: break-word; }
pre.diff span { display: block; }
pre.diff .add { background: #e6ffec; } pre.diff .del { background: #ffebe9; }
.badge { display: inline-block; padding: 0.05em 0.55em; border-radius: 0.8em; color: white;
         font-size: 0.85em; font-weight: bold; }
.ok { background: #2ca02c; } .bad { background: #d62728; } .warn { background: #e08a00; }
.other { background: #777; }
.graph { overflow-x: auto; border: 1px solid #eee; padding: 0.4em; }
.graph svg { max-width: 100%; height: auto; }
.legend { font-size: 0.85em; color: #555; }
.pictures { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; } figure img { max-width: 100%; border: 1px solid #ccc; }
figcaption { font-size: 0.85em; color: #555; }
nav a { margin-right: 0.6em; }
.verdict { padding: 0.2em 1em 1em; border: 3px solid #777; border-radius: 6px; margin-top: 2em; }
.verdict.success { border-color: #2ca02c; } .verdict.failure { border-color: #d62728; }
.verdict-line { font-size: 1.3em; font-weight: bold; }
.note { color: #666; font-style: italic; }
details { margin: 0.3em 0; } summary { cursor: pointer; color: #335; }
)css";

std::string ShortNumber(double v, int digits) { return fmt::format("{:.{}g}", v, digits); }

}  // namespace ifl::report
