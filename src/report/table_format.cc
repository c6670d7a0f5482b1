#include "report/table_format.h"

#include <fmt/core.h>

#include <cmath>

namespace ifl::report {

namespace {

// CSV field quoting (RFC 4180): quote when the field holds a comma, quote or newline.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Number(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

Json CellJson(const PaperTable& table, const TableCell& cell) {
  if (!cell.present) return nullptr;
  Json j = {{"n", cell.n}};
  if (table.kind == CellKind::kSuccessRate) {
    j["successes"] = cell.successes;
    j["success_rate"] = cell.value;
  } else {
    j["mean"] = cell.value;
    j["std"] = cell.std;
  }
  return j;
}

}  // namespace

Result<TableFormat> ParseTableFormat(std::string_view text) {
  if (text == "md" || text == "markdown") return TableFormat::kMarkdown;
  if (text == "csv") return TableFormat::kCsv;
  if (text == "json") return TableFormat::kJson;
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("unknown format '{}' (md, csv, json)", text));
}

std::string FormatCell(const PaperTable& table, const TableCell& cell) {
  if (!cell.present) return "–";
  if (table.kind == CellKind::kSuccessRate) {
    return fmt::format("{:.0f}% ({}/{})", 100.0 * cell.value, cell.successes, cell.n);
  }
  return fmt::format("{} ± {}", Number(cell.value, table.decimals),
                     Number(cell.std, table.decimals));
}

std::string FormatDrop(const TableCell& drop) {
  if (!drop.present) return "–";
  return fmt::format("{:.1f}%", 100.0 * drop.value);
}

std::string ToMarkdown(const PaperTable& table) {
  const bool conditions = !table.condition_header.empty();
  std::string out = fmt::format("**{}**\n\n| Method |", table.title);
  if (conditions) out += fmt::format(" {} |", table.condition_header);
  for (const auto& label : table.task_labels) out += fmt::format(" {} |", label);
  out += conditions ? " Avg | Avg. Drop |\n|---|---|" : " Avg |\n|---|";
  for (std::size_t i = 0; i < table.tasks.size(); ++i) out += "---|";
  out += conditions ? "---|---|\n" : "---|\n";
  for (const auto& row : table.rows) {
    out += fmt::format("| {} |", row.label);
    if (conditions) out += fmt::format(" {} |", row.condition_label);
    for (const auto& cell : row.cells) out += fmt::format(" {} |", FormatCell(table, cell));
    std::string avg = "–";
    if (row.average.present) {
      avg = table.kind == CellKind::kSuccessRate ? fmt::format("{:.0f}%", 100.0 * row.average.value)
                                                 : Number(row.average.value, table.decimals);
    }
    out += fmt::format(" {} |", avg);
    if (conditions) out += fmt::format(" {} |", FormatDrop(row.drop));
    out += "\n";
  }
  if (table.rows.empty()) out += fmt::format("| ({}) |\n", table.empty_note);
  return out;
}

std::string ToCsv(const std::vector<PaperTable>& tables) {
  std::string out = "table,method,task,n,successes,value,std,condition\n";
  for (const auto& table : tables) {
    const bool rate = table.kind == CellKind::kSuccessRate;
    for (const auto& row : table.rows) {
      // `summary`: the row average or drop (no std, no success count for the drop).
      auto line = [&](const std::string& task, const TableCell& cell, bool summary, bool drop) {
        if (!cell.present) return;
        out += fmt::format(
            "{},{},{},{},{},{},{},{}\n", table.id, CsvField(row.method), CsvField(task), cell.n,
            rate && !drop ? std::to_string(cell.successes) : "", fmt::format("{:.6g}", cell.value),
            rate || summary ? "" : fmt::format("{:.6g}", cell.std), CsvField(row.condition));
      };
      for (std::size_t i = 0; i < table.tasks.size(); ++i) {
        line(table.tasks[i], row.cells[i], false, false);
      }
      line("avg", row.average, true, false);
      line("drop", row.drop, true, true);
    }
  }
  return out;
}

Json ToJson(const PaperTable& table) {
  Json rows = Json::array();
  for (const auto& row : table.rows) {
    Json cells = Json::object();
    for (std::size_t i = 0; i < table.tasks.size(); ++i) {
      cells[table.tasks[i]] = CellJson(table, row.cells[i]);
    }
    Json j = {{"method", row.method},
              {"label", row.label},
              {"cells", cells},
              {"average", row.average.present ? Json(row.average.value) : Json(nullptr)}};
    if (!table.condition_header.empty()) {
      j["condition"] = row.condition;
      j["condition_label"] = row.condition_label;
      j["drop"] =
          row.drop.present ? Json{{"tasks", row.drop.n}, {"value", row.drop.value}} : Json(nullptr);
    }
    rows.push_back(std::move(j));
  }
  Json out = {{"id", table.id},
              {"title", table.title},
              {"kind", table.kind == CellKind::kSuccessRate ? "success_rate" : "mean_std"},
              {"unit", table.unit},
              {"tasks", table.tasks},
              {"task_labels", table.task_labels},
              {"rows", rows}};
  if (!table.condition_header.empty()) out["condition_header"] = table.condition_header;
  return out;
}

std::string RenderTables(const std::vector<PaperTable>& tables, TableFormat format) {
  switch (format) {
    case TableFormat::kMarkdown: {
      std::string out;
      for (std::size_t i = 0; i < tables.size(); ++i) {
        if (i > 0) out += "\n";
        out += ToMarkdown(tables[i]);
      }
      return out;
    }
    case TableFormat::kCsv:
      return ToCsv(tables);
    case TableFormat::kJson: {
      Json all = Json::array();
      for (const auto& t : tables) all.push_back(ToJson(t));
      return all.dump(2) + "\n";
    }
  }
  return {};
}

}  // namespace ifl::report
