// Printing paper tables: Markdown (the paper's layout, success as "90% (9/10)", means as
// "1.30 ± 0.82", missing cells "–"), CSV (long format, one line per cell, for analysis) and
// JSON (every cell with its count).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "report/paper_table.h"

namespace ifl::report {

enum class TableFormat { kMarkdown, kCsv, kJson };

// "md" (or "markdown"), "csv", "json".
Result<TableFormat> ParseTableFormat(std::string_view text);

std::string FormatCell(const PaperTable& table, const TableCell& cell);

std::string ToMarkdown(const PaperTable& table);
// Header "table,method,task,n,successes,value,std"; value is the success rate in [0, 1] or the
// mean; std is empty for success rates; the row average has task "avg".
std::string ToCsv(const std::vector<PaperTable>& tables);
Json ToJson(const PaperTable& table);

// Every table in `format`: Markdown tables separated by blank lines, one CSV, or a JSON array.
std::string RenderTables(const std::vector<PaperTable>& tables, TableFormat format);

}  // namespace ifl::report
