#include "report/store_index_html.h"

#include <fmt/format.h>

#include "report/html_text.h"
#include "report/table_format.h"

namespace ifl::report {

namespace {

std::string TableHtml(const PaperTable& t) {
  std::string out = fmt::format("<h2>{}</h2>\n", HtmlEscape(t.title));
  if (t.rows.empty())
    return out + fmt::format("<p class=\"note\">{}</p>\n", HtmlEscape(t.empty_note));
  const bool conditions = !t.condition_header.empty();
  out += "<table class=\"paper-table\"><tr><th>Method</th>";
  if (conditions) out += fmt::format("<th>{}</th>", HtmlEscape(t.condition_header));
  for (const std::string& label : t.task_labels)
    out += fmt::format("<th>{}</th>", HtmlEscape(label));
  out += conditions ? "<th>Avg.</th><th>Avg. Drop</th></tr>\n" : "<th>Avg.</th></tr>\n";
  for (const TableRow& row : t.rows) {
    out += fmt::format("<tr><td>{}</td>", HtmlEscape(row.label));
    if (conditions) out += fmt::format("<td>{}</td>", HtmlEscape(row.condition_label));
    for (const TableCell& cell : row.cells) {
      out += fmt::format("<td>{}</td>", HtmlEscape(FormatCell(t, cell)));
    }
    out += fmt::format("<td>{}</td>", HtmlEscape(FormatCell(t, row.average)));
    if (conditions) out += fmt::format("<td>{}</td>", HtmlEscape(FormatDrop(row.drop)));
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace

std::string StoreIndexHtml(const std::string& store_name, const std::vector<PaperTable>& tables,
                           const std::vector<IndexEntry>& entries) {
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>instructflow results: {0}</title>\n<style>{1}</style>\n</head>\n<body>\n"
      "<h1>Results of <code>{0}</code></h1>\n<p>{2} episode{3}; each row of the list at the "
      "end links to the episode's own page.</p>\n",
      HtmlEscape(store_name), kReportStyle, entries.size(), entries.size() == 1 ? "" : "s");
  for (const PaperTable& t : tables) html += TableHtml(t);
  html +=
      "<h2 id=\"episodes\">Episodes</h2>\n<table class=\"episodes\"><tr><th>task</th>"
      "<th>method</th><th>seed</th><th>condition</th><th>outcome</th><th>feedback rounds</th>"
      "<th>wall time</th><th>model calls</th><th>page</th></tr>\n";
  for (const IndexEntry& e : entries) {
    const eval::EpisodeSummary& s = e.summary;
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td><a href=\"{}\">report</a></td></tr>\n",
        HtmlEscape(s.key.task), HtmlEscape(s.key.method), s.key.seed,
        HtmlEscape(s.key.noise.ToString()),
        s.success ? "<span class=\"badge ok\">goal met</span>"
                  : "<span class=\"badge bad\">not solved</span>",
        s.feedback_rounds, s.wall_seconds ? fmt::format("{:.1f} s", *s.wall_seconds) : "–",
        s.model_calls ? std::to_string(*s.model_calls) : "–", HtmlEscape(e.page));
  }
  return html + "</table>\n</body>\n</html>\n";
}

}  // namespace ifl::report
